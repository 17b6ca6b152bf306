// Recursive coordinate bisection: space split into one box per rank so that
// each box holds an equal share of the work.
//
// The domain is cut across its longest side at the point where the work on
// one side is the share of the ranks given to it (half of them, or for an
// odd count the smaller half), and each side is cut again until every rank
// has a box. The boxes tile the domain; a point belongs to the box that
// holds it, boxes being half-open, [min, max), so that a point on a cut has
// one owner. The result depends only on the points and their weights, not
// on their order or on the ranks that compute it: every rank computes the
// same decomposition from the same points (docs/parallel.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace swell {

struct Subdomain {
    Eigen::Vector3d min, max;  // half-open: [min, max) on every axis
    bool holds(const Eigen::Vector3d& x, int dimension) const;
};

struct Decomposition {
    std::vector<Subdomain> boxes;  // boxes[r] is rank r's
    std::vector<int> owner;        // owner[i]: the rank of point i

    // The rank whose box holds x (x inside the domain), found through the
    // cuts, not by trying every box.
    int owner_of(const Eigen::Vector3d& x) const;

    // The cuts, kept for owner_of: a tree whose leaves are ranks.
    struct Cut {
        int axis = -1;               // -1: a leaf, `rank` below
        double at = 0;               // points with x[axis] < at go to `below`
        int below = -1, above = -1;  // indices into cuts
        int rank = -1;
    };
    std::vector<Cut> cuts;  // cuts[0] is the root
};

// Splits the domain [domain_min, domain_max) among `parts` ranks for the n
// points whose coordinates are x[0..dimension-1][i], each weighing weight[i]
// (nullptr: 1 each; an integer, as work counted in pairs is, so that the
// sums are exact in any order). Points outside the domain are an error (the caller
// keeps its points in the domain). parts >= 1; parts may exceed the number
// of points (some boxes then hold none).
Decomposition bisect_coordinates(const double* const x[3], int dimension, std::size_t n,
                                 const std::uint32_t* weight, int parts,
                                 const Eigen::Vector3d& domain_min,
                                 const Eigen::Vector3d& domain_max);

}  // namespace swell
