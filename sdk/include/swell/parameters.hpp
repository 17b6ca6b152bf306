// Declared parameters: the single source of truth for a scene value's name,
// type, default, unit, range and meaning.
//
// A plugin type lists its parameters once, with the builders below. From that
// list the core validates scenes, fills in defaults in the resolved scene,
// prints `swell plugins TYPE`, writes the JSON Schema and the scene reference.
//
//   static std::vector<swell::ParameterSpec> parameters() {
//       return {
//           swell::number("gamma").default_value(7.0).at_least(1.0)
//               .describe("Tait exponent"),
//           swell::number("c").unit_of("m/s").greater_than(0.0)
//               .describe("numerical speed of sound"),   // no default: required
//       };
//   }
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace swell {

using Json = nlohmann::json;

enum class ValueKind {
    Number,      // a JSON number (double)
    Integer,     // a JSON integer
    Boolean,     // true or false
    String,      // any string
    Choice,      // a string from a fixed list
    Vector,      // numbers; length = scene dimension unless a fixed length is given
    NumberList,  // numbers, any length
    StringList,  // strings, any length
    Object,      // an object with declared members
    ObjectList,  // an array of objects with declared members
    Plugin,      // {"type": NAME, ...}: an instance of a plugin type of one category
    PluginList,  // an array of plugin instances of one category
};

const char* to_string(ValueKind kind);

// How a missing value is treated.
enum class Presence {
    Required,   // missing is an error
    Defaulted,  // missing takes default_value
    Optional,   // missing stays missing (the feature is off)
};

struct ParameterSpec {
    std::string name;
    ValueKind kind = ValueKind::Number;
    Presence presence = Presence::Required;
    Json default_json;  // used when presence == Defaulted
    std::string unit;   // SI unit, "" for dimensionless
    std::string text;   // one or two sentences for the reference
    std::optional<double> minimum, maximum;
    bool minimum_exclusive = false, maximum_exclusive = false;
    std::vector<std::string> choices;    // for Choice
    int length = 0;                      // for Vector: 0 = scene dimension, n = exactly n
    std::string category;                // for Plugin and PluginList
    std::vector<ParameterSpec> members;  // for Object and ObjectList

    // Builders. Each returns *this so that declarations read as one expression.
    ParameterSpec& default_value(Json value) {
        presence = Presence::Defaulted;
        default_json = std::move(value);
        return *this;
    }
    ParameterSpec& optional() {
        presence = Presence::Optional;
        return *this;
    }
    ParameterSpec& unit_of(std::string u) {
        unit = std::move(u);
        return *this;
    }
    ParameterSpec& describe(std::string t) {
        text = std::move(t);
        return *this;
    }
    ParameterSpec& at_least(double v) {
        minimum = v;
        minimum_exclusive = false;
        return *this;
    }
    ParameterSpec& greater_than(double v) {
        minimum = v;
        minimum_exclusive = true;
        return *this;
    }
    ParameterSpec& at_most(double v) {
        maximum = v;
        maximum_exclusive = false;
        return *this;
    }
    ParameterSpec& less_than(double v) {
        maximum = v;
        maximum_exclusive = true;
        return *this;
    }
    ParameterSpec& with_length(int n) {
        length = n;
        return *this;
    }

    // "a number in (0, inf)", "one of 'a', 'b'", ... for messages and docs.
    std::string expectation() const;
    // "[0, 1]", "(0, inf)", "" when unbounded.
    std::string range_text() const;
};

// Builders for each kind of value.
ParameterSpec number(std::string name);
ParameterSpec integer(std::string name);
ParameterSpec boolean(std::string name);
ParameterSpec string(std::string name);
ParameterSpec choice(std::string name, std::vector<std::string> choices);
ParameterSpec vector(std::string name);  // length = scene dimension
ParameterSpec number_list(std::string name);
ParameterSpec string_list(std::string name);
ParameterSpec object(std::string name, std::vector<ParameterSpec> members);
ParameterSpec object_list(std::string name, std::vector<ParameterSpec> members);
ParameterSpec plugin(std::string name, std::string category);
ParameterSpec plugin_list(std::string name, std::string category);

// Read access to one validated, default-filled parameter object. Every value a
// plugin reads through this class has already been checked against its
// declaration, so the accessors do not fail for declared names.
class Parameters {
  public:
    Parameters(const Json& values, std::string pointer)
        : values_(values), pointer_(std::move(pointer)) {}

    double number(const std::string& name) const { return values_.at(name).get<double>(); }
    long long integer(const std::string& name) const { return values_.at(name).get<long long>(); }
    bool boolean(const std::string& name) const { return values_.at(name).get<bool>(); }
    std::string string(const std::string& name) const {
        return values_.at(name).get<std::string>();
    }
    bool has(const std::string& name) const { return values_.contains(name); }
    Eigen::Vector3d vector3(const std::string& name) const;  // 2D vectors get z = 0
    std::vector<double> numbers(const std::string& name) const {
        return values_.at(name).get<std::vector<double>>();
    }
    const Json& json() const { return values_; }
    // The JSON pointer of this object in the scene, for messages: "/fluid/eos".
    const std::string& pointer() const { return pointer_; }

  private:
    const Json& values_;
    std::string pointer_;
};

}  // namespace swell
