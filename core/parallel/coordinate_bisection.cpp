#include "parallel/coordinate_bisection.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>

namespace swell {

bool Subdomain::holds(const Eigen::Vector3d& x, int dimension) const {
    for (int a = 0; a < dimension; ++a)
        if (x[a] < min[a] || x[a] >= max[a])
            return false;
    return true;
}

int Decomposition::owner_of(const Eigen::Vector3d& x) const {
    int c = 0;
    while (cuts[static_cast<std::size_t>(c)].axis >= 0) {
        const Cut& cut = cuts[static_cast<std::size_t>(c)];
        c = x[cut.axis] < cut.at ? cut.below : cut.above;
    }
    return cuts[static_cast<std::size_t>(c)].rank;
}

namespace {

struct Bisection {
    const double* const* x;
    int dimension;
    const std::uint32_t* weight;
    Decomposition& out;

    std::uint64_t weight_of(std::uint32_t i) const { return weight ? weight[i] : 1; }

    // Splits `box` among ranks [first, first + parts) for the points in
    // [begin, end); returns the index of the cut (or leaf) made.
    int split(Subdomain box, std::uint32_t* begin, std::uint32_t* end, int first, int parts) {
        const int here = static_cast<int>(out.cuts.size());
        out.cuts.emplace_back();
        if (parts == 1) {
            out.cuts[static_cast<std::size_t>(here)].rank = first;
            out.boxes[static_cast<std::size_t>(first)] = box;
            for (std::uint32_t* p = begin; p != end; ++p)
                out.owner[*p] = first;
            return here;
        }
        int axis = 0;
        for (int a = 1; a < dimension; ++a)
            if (box.max[a] - box.min[a] > box.max[axis] - box.min[axis])
                axis = a;
        const int below_parts = parts / 2;
        const double* c = x[axis];
        std::sort(begin, end, [c](std::uint32_t i, std::uint32_t j) { return c[i] < c[j]; });
        std::uint64_t total = 0;
        for (std::uint32_t* p = begin; p != end; ++p)
            total += weight_of(*p);
        // The first point whose cumulative weight reaches the share below,
        // moved on past points at the same coordinate: a cut between two
        // distinct coordinates, midway, whatever order equal ones came in.
        const std::uint64_t target =
            total * static_cast<std::uint64_t>(below_parts) / static_cast<std::uint64_t>(parts);
        std::uint32_t* cut = begin;
        std::uint64_t sum = 0;
        while (cut != end && sum + weight_of(*cut) <= target)
            sum += weight_of(*cut++);
        if (cut != begin && cut != end && sum < target &&
            (target - sum) * 2 > weight_of(*cut))  // nearer the share with the next point in
            ++cut;
        while (cut != begin && cut != end && c[*cut] == c[*(cut - 1)])
            ++cut;
        double at;
        if (cut == begin || cut == end)  // no points, or none distinct: split space by share
            at = box.min[axis] + (box.max[axis] - box.min[axis]) * below_parts / parts;
        else
            at = 0.5 * (c[*(cut - 1)] + c[*cut]);
        // Points at `at` itself belong above; midway between distinct
        // coordinates, none is there, but split space by share may land on one.
        std::uint32_t* middle =
            std::partition(begin, end, [c, at](std::uint32_t i) { return c[i] < at; });
        Subdomain below = box, above = box;
        below.max[axis] = at;
        above.min[axis] = at;
        const int b = split(below, begin, middle, first, below_parts);
        const int t = split(above, middle, end, first + below_parts, parts - below_parts);
        Decomposition::Cut& made = out.cuts[static_cast<std::size_t>(here)];
        made.axis = axis;
        made.at = at;
        made.below = b;
        made.above = t;
        return here;
    }
};

}  // namespace

Decomposition bisect_coordinates(const double* const x[3], int dimension, std::size_t n,
                                 const std::uint32_t* weight, int parts,
                                 const Eigen::Vector3d& domain_min,
                                 const Eigen::Vector3d& domain_max) {
    if (parts < 1)
        throw std::invalid_argument("bisect_coordinates: " + std::to_string(parts) + " parts");
    Decomposition d;
    d.boxes.resize(static_cast<std::size_t>(parts));
    d.owner.assign(n, -1);
    Subdomain domain{domain_min, domain_max};
    for (int a = dimension; a < 3; ++a) {  // the axes a 2D scene has not
        domain.min[a] = 0;
        domain.max[a] = 0;
    }
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d p(x[0][i], x[1][i], dimension == 3 ? x[2][i] : 0.0);
        if (!domain.holds(p, dimension))
            throw std::invalid_argument("bisect_coordinates: point " + std::to_string(i) +
                                        " lies outside the domain");
    }
    std::vector<std::uint32_t> points(n);
    std::iota(points.begin(), points.end(), 0u);
    Bisection{x, dimension, weight, d}.split(domain, points.data(), points.data() + n, 0, parts);
    return d;
}

}  // namespace swell
