// The particle store: every point of a run, fluid or not, as a structure of
// arrays.
//
// Each field is one or more contiguous columns of doubles: a scalar field is
// one column, a vector field one column per dimension (a 2D run has no third
// column). Three fields always exist: "position" (vector), and the integer
// columns kind() and id(). Any other field exists only once some part of the
// run has declared it, so a scene pays only for the physics it names.
//
// Pointers returned by the accessors stay valid until the next call that
// changes the number of points or the set of fields (add_points, remove_if,
// permute, declare_*).
//
// A point's index is not its identity: the core sorts the store into cell
// order every few steps (/performance/sort_every), and removals shift indices.
// A plugin that follows points from one step to the next keeps their id().
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace swell {

// What a point is. The order is part of the checkpoint format: append only.
enum class Kind : std::uint8_t {
    Fluid = 0,  // moved by the SPH equations
    Wall = 1,   // fixed in place, may carry a prescribed velocity
    Rigid = 2,  // belongs to a rigid body, moved by the body
    Ghost = 3,  // outside the domain or in an inflow layer: takes part in sums, not moved by them
};
constexpr int kind_count = 4;
const char* to_string(Kind kind);

// A vector field seen as its component columns. c[2] is null in 2D.
struct ConstVectorColumns {
    const double* c[3] = {nullptr, nullptr, nullptr};
    const double* operator[](int axis) const { return c[axis]; }
};
struct VectorColumns {
    double* c[3] = {nullptr, nullptr, nullptr};
    double* operator[](int axis) const { return c[axis]; }
    operator ConstVectorColumns() const { return {{c[0], c[1], c[2]}}; }
};

class ParticleStore {
  public:
    explicit ParticleStore(int dimension);

    int dimension() const { return dimension_; }
    std::size_t size() const { return kind_.size(); }

    // Fields. Declaring an existing field with the same shape does nothing;
    // with another shape it throws, as does a name with a '.' (reserved for
    // the columns of vector fields). New points get `initial` in every column.
    void declare_scalar(const std::string& name, double initial = 0.0);
    void declare_vector(const std::string& name, double initial = 0.0);
    bool has(const std::string& name) const;
    bool is_vector(const std::string& name) const;
    std::vector<std::string> field_names() const;

    // Throws std::out_of_range naming the known fields when `name` is not declared.
    double* scalar(const std::string& name);
    const double* scalar(const std::string& name) const;
    VectorColumns vector(const std::string& name);
    ConstVectorColumns vector(const std::string& name) const;
    Eigen::Vector3d vector_at(const std::string& name, std::size_t i) const;  // z = 0 in 2D
    void set_vector_at(const std::string& name, std::size_t i, const Eigen::Vector3d& v);

    Kind* kind() { return kind_.data(); }
    const Kind* kind() const { return kind_.data(); }
    // Ids are unique over the whole run: a removed point's id is never reused.
    const std::uint64_t* id() const { return id_.data(); }
    std::uint64_t next_id() const { return next_id_; }

    // Appends n points of one kind, every field at its initial value; returns
    // the index of the first new point. Throws std::length_error, as
    // check_room_for(n) does, when they would not fit in memory.
    std::size_t add_points(std::size_t n, Kind kind);
    // Throws std::length_error, with the figures, when n more points (with
    // the fields declared now and their neighbour lists) would take more than
    // 80% of this machine's memory or more than 2^32 - 1 points in all. A
    // plugin that builds many points before adding them (a layer over a face)
    // calls it first, so that a scene asking for too many is refused before
    // anything is allocated.
    void check_room_for(std::size_t n) const;
    // Removes every point for which remove(i) is true, keeping the others in
    // their order. Returns how many were removed.
    std::size_t remove_if(const std::function<bool(std::size_t)>& remove);
    // Reorders the points: new point k is old point order[k]. order must be a permutation.
    void permute(const std::vector<std::uint32_t>& order);

    std::size_t count(Kind kind) const;

    // Raw access for checkpoints: every column by name ("velocity.1", "density").
    struct Column {
        std::vector<double> values;
        double initial = 0.0;
    };
    const std::map<std::string, Column>& columns() const { return columns_; }
    // Restores a whole store; used by checkpoint readers.
    void restore(std::vector<Kind> kinds, std::vector<std::uint64_t> ids, std::uint64_t next_id,
                 std::map<std::string, Column> columns);

  private:
    std::string column_name(const std::string& field, int axis) const;
    Column& column(const std::string& name);
    const Column& column(const std::string& name) const;
    [[noreturn]] void unknown_field(const std::string& name) const;

    int dimension_;
    std::vector<Kind> kind_;
    std::vector<std::uint64_t> id_;
    std::uint64_t next_id_ = 0;
    std::map<std::string, Column> columns_;  // "density", "velocity.0", ...
    std::map<std::string, bool> fields_;     // field name -> is vector
};

}  // namespace swell
