#include "swell/particle_store.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <type_traits>

#include "machine/memory_budget.hpp"

namespace swell {

namespace {
// f(values) for every column of the map, one column per thread at a time
// (the columns are independent).
template <class Columns, class F>
void for_each_column_in_parallel(Columns& columns, F f) {
    std::vector<std::vector<double>*> values;
    for (auto& [name, column] : columns)
        values.push_back(&column.values);
#pragma omp parallel for schedule(dynamic, 1)
    for (std::ptrdiff_t c = 0; c < static_cast<std::ptrdiff_t>(values.size()); ++c)
        f(*values[static_cast<std::size_t>(c)]);
}
}  // namespace

const char* to_string(Kind kind) {
    switch (kind) {
        case Kind::Fluid:
            return "fluid";
        case Kind::Wall:
            return "wall";
        case Kind::Rigid:
            return "rigid";
        case Kind::Ghost:
            return "ghost";
    }
    return "unknown";
}

ParticleStore::ParticleStore(int dimension) : dimension_(dimension) {
    if (dimension != 2 && dimension != 3)
        throw std::invalid_argument("ParticleStore: dimension must be 2 or 3, got " +
                                    std::to_string(dimension));
    declare_vector("position");
}

std::string ParticleStore::column_name(const std::string& field, int axis) const {
    return field + "." + std::to_string(axis);
}

namespace {
// Column names are "field" or "field.axis"; a '.' in a field's name would make
// the shape of a restored store ambiguous.
void check_field_name(const std::string& name) {
    if (name.empty() || name.find('.') != std::string::npos)
        throw std::invalid_argument("particle field name '" + name +
                                    "' must be non-empty and contain no '.'");
}
}  // namespace

void ParticleStore::declare_scalar(const std::string& name, double initial) {
    check_field_name(name);
    if (auto it = fields_.find(name); it != fields_.end()) {
        if (it->second)
            throw std::logic_error("field '" + name + "' exists as a vector");
        return;
    }
    fields_[name] = false;
    columns_[name] = Column{std::vector<double>(size(), initial), initial};
}

void ParticleStore::declare_vector(const std::string& name, double initial) {
    check_field_name(name);
    if (auto it = fields_.find(name); it != fields_.end()) {
        if (!it->second)
            throw std::logic_error("field '" + name + "' exists as a scalar");
        return;
    }
    fields_[name] = true;
    for (int d = 0; d < dimension_; ++d)
        columns_[column_name(name, d)] = Column{std::vector<double>(size(), initial), initial};
}

bool ParticleStore::has(const std::string& name) const {
    return fields_.count(name) != 0;
}

bool ParticleStore::is_vector(const std::string& name) const {
    auto it = fields_.find(name);
    return it != fields_.end() && it->second;
}

std::vector<std::string> ParticleStore::field_names() const {
    std::vector<std::string> names;
    for (const auto& [name, is_vec] : fields_)
        names.push_back(name);
    return names;
}

void ParticleStore::unknown_field(const std::string& name) const {
    std::string known;
    for (const auto& [field, is_vec] : fields_)
        known += (known.empty() ? "" : ", ") + field;
    throw std::out_of_range("particle field '" + name + "' is not declared; declared: " + known);
}

ParticleStore::Column& ParticleStore::column(const std::string& name) {
    auto it = columns_.find(name);
    if (it == columns_.end())
        unknown_field(name);
    return it->second;
}

const ParticleStore::Column& ParticleStore::column(const std::string& name) const {
    auto it = columns_.find(name);
    if (it == columns_.end())
        unknown_field(name);
    return it->second;
}

double* ParticleStore::scalar(const std::string& name) {
    if (is_vector(name))
        unknown_field(name + " (a vector field)");
    return column(name).values.data();
}

const double* ParticleStore::scalar(const std::string& name) const {
    if (is_vector(name))
        unknown_field(name + " (a vector field)");
    return column(name).values.data();
}

VectorColumns ParticleStore::vector(const std::string& name) {
    if (!is_vector(name))
        unknown_field(name);
    VectorColumns v;
    for (int d = 0; d < dimension_; ++d)
        v.c[d] = column(column_name(name, d)).values.data();
    return v;
}

ConstVectorColumns ParticleStore::vector(const std::string& name) const {
    if (!is_vector(name))
        unknown_field(name);
    ConstVectorColumns v;
    for (int d = 0; d < dimension_; ++d)
        v.c[d] = column(column_name(name, d)).values.data();
    return v;
}

Eigen::Vector3d ParticleStore::vector_at(const std::string& name, std::size_t i) const {
    ConstVectorColumns v = vector(name);
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    for (int d = 0; d < dimension_; ++d)
        out[d] = v.c[d][i];
    return out;
}

void ParticleStore::set_vector_at(const std::string& name, std::size_t i,
                                  const Eigen::Vector3d& value) {
    VectorColumns v = vector(name);
    for (int d = 0; d < dimension_; ++d)
        v.c[d][i] = value[d];
}

void ParticleStore::check_room_for(std::size_t n) const {
    // The neighbours of a full lattice at h = spacing: the store does not
    // know the scene's smoothing ratio (the scene loader's estimate does).
    const double each =
        bytes_per_point(columns_.size(), neighbours_within_support(dimension_, 1.0));
    if (const auto shortfall =
            memory_shortfall(static_cast<double>(size()) + static_cast<double>(n), each))
        throw std::length_error("adding " + std::to_string(n) + " points to the " +
                                std::to_string(size()) + " there are would make " + *shortfall);
}

std::size_t ParticleStore::add_points(std::size_t n, Kind kind) {
    check_room_for(n);
    const std::size_t first = size();
    kind_.resize(first + n, kind);
    id_.resize(first + n);
    std::iota(id_.begin() + static_cast<std::ptrdiff_t>(first), id_.end(), next_id_);
    next_id_ += n;
    for (auto& [name, col] : columns_)
        col.values.resize(first + n, col.initial);
    return first;
}

std::size_t ParticleStore::remove_if(const std::function<bool(std::size_t)>& remove) {
    const std::size_t n = size();
    // The kept points as runs [begin, end) of consecutive indices: boundaries
    // remove a few points a step, scattered through the store (past a face
    // here and there), so every column is moved in a few long block copies,
    // not point by point.
    struct Run {
        std::size_t begin, end;
    };
    std::vector<Run> kept_runs;
    std::size_t removed = 0, run_begin = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (remove(i)) {
            if (i > run_begin)
                kept_runs.push_back({run_begin, i});
            run_begin = i + 1;
            ++removed;
        }
    if (removed == 0)
        return 0;
    if (n > run_begin)
        kept_runs.push_back({run_begin, n});
    const std::size_t kept = n - removed;
    // Points before the first removed one stay where they are; each later
    // run moves down onto the gap before it (memmove: the ranges may overlap).
    auto compact = [&](auto& values) {
        std::size_t to = 0;
        for (const Run& r : kept_runs) {
            if (r.begin != to)
                std::copy(values.begin() + static_cast<std::ptrdiff_t>(r.begin),
                          values.begin() + static_cast<std::ptrdiff_t>(r.end),
                          values.begin() + static_cast<std::ptrdiff_t>(to));
            to += r.end - r.begin;
        }
        values.resize(kept);
    };
    compact(kind_);
    compact(id_);
    for_each_column_in_parallel(columns_, compact);
    return removed;
}

void ParticleStore::permute(const std::vector<std::uint32_t>& order) {
    const std::size_t n = size();
    if (order.size() != n)
        throw std::invalid_argument("permute: order has the wrong length");
    auto apply = [&](auto& values) {
        // Each thread keeps the buffer a column leaves behind for the next
        // column it reorders: a sort makes no new columns (fresh pages, filled
        // with zeros first) once every thread has one.
        thread_local std::remove_reference_t<decltype(values)> reordered;
        reordered.resize(n);
        for (std::size_t k = 0; k < n; ++k)
            reordered[k] = values[order[k]];
        values.swap(reordered);
    };
    apply(kind_);
    apply(id_);
    for_each_column_in_parallel(columns_, apply);
}

std::size_t ParticleStore::count(Kind kind) const {
    std::size_t c = 0;
    for (Kind k : kind_)
        c += (k == kind) ? 1 : 0;
    return c;
}

void ParticleStore::restore(std::vector<Kind> kinds, std::vector<std::uint64_t> ids,
                            std::uint64_t next_id, std::map<std::string, Column> columns) {
    kind_ = std::move(kinds);
    id_ = std::move(ids);
    next_id_ = next_id;
    columns_ = std::move(columns);
    fields_.clear();
    for (const auto& [name, col] : columns_) {
        auto dot = name.rfind('.');
        if (dot != std::string::npos)
            fields_[name.substr(0, dot)] = true;
        else
            fields_[name] = false;
    }
}

}  // namespace swell
