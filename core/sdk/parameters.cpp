// The SDK's parameter builders and their human-readable descriptions.
#include "swell/parameters.hpp"

#include <cmath>
#include <sstream>

namespace swell {

const char* to_string(ValueKind kind) {
    switch (kind) {
        case ValueKind::Number:
            return "number";
        case ValueKind::Integer:
            return "integer";
        case ValueKind::Boolean:
            return "boolean";
        case ValueKind::String:
            return "string";
        case ValueKind::Choice:
            return "choice";
        case ValueKind::Vector:
            return "vector";
        case ValueKind::NumberList:
            return "number list";
        case ValueKind::StringList:
            return "string list";
        case ValueKind::Object:
            return "object";
        case ValueKind::ObjectList:
            return "object list";
        case ValueKind::Plugin:
            return "plugin";
        case ValueKind::PluginList:
            return "plugin list";
    }
    return "?";
}

namespace {
std::string format_bound(double v) {
    if (std::isinf(v))
        return v > 0 ? "inf" : "-inf";
    std::ostringstream s;
    s << v;
    return s.str();
}

ParameterSpec make(std::string name, ValueKind kind) {
    ParameterSpec spec;
    spec.name = std::move(name);
    spec.kind = kind;
    return spec;
}
}  // namespace

std::string ParameterSpec::range_text() const {
    if (!minimum && !maximum)
        return "";
    std::string text = minimum ? (minimum_exclusive ? "(" : "[") + format_bound(*minimum) : "(-inf";
    text += ", ";
    text += maximum ? format_bound(*maximum) + (maximum_exclusive ? ")" : "]") : "inf)";
    return text;
}

std::string ParameterSpec::expectation() const {
    std::string range = range_text();
    std::string in_range = range.empty() ? "" : " in " + range;
    switch (kind) {
        case ValueKind::Number:
            return "a number" + in_range;
        case ValueKind::Integer:
            return "an integer" + in_range;
        case ValueKind::Boolean:
            return "true or false";
        case ValueKind::String:
            return "a string";
        case ValueKind::Choice: {
            std::string text = "one of ";
            for (std::size_t i = 0; i < choices.size(); ++i)
                text += (i ? ", '" : "'") + choices[i] + "'";
            return text;
        }
        case ValueKind::Vector:
            return (length == 0 ? std::string("an array of one number per dimension")
                                : "an array of " + std::to_string(length) + " numbers") +
                   in_range;
        case ValueKind::NumberList:
            return "an array of numbers" + in_range;
        case ValueKind::StringList:
            return "an array of strings";
        case ValueKind::Object:
            return "an object";
        case ValueKind::ObjectList:
            return "an array of objects";
        case ValueKind::Plugin:
            return "an object {\"type\": NAME, ...} with NAME a type of category '" + category +
                   "'";
        case ValueKind::PluginList:
            return "an array of objects {\"type\": NAME, ...} with NAME a type of category '" +
                   category + "'";
    }
    return "?";
}

ParameterSpec number(std::string name) {
    return make(std::move(name), ValueKind::Number);
}
ParameterSpec integer(std::string name) {
    return make(std::move(name), ValueKind::Integer);
}
ParameterSpec boolean(std::string name) {
    return make(std::move(name), ValueKind::Boolean);
}
ParameterSpec string(std::string name) {
    return make(std::move(name), ValueKind::String);
}
ParameterSpec choice(std::string name, std::vector<std::string> choices) {
    ParameterSpec spec = make(std::move(name), ValueKind::Choice);
    spec.choices = std::move(choices);
    return spec;
}
ParameterSpec vector(std::string name) {
    return make(std::move(name), ValueKind::Vector);
}
ParameterSpec number_list(std::string name) {
    return make(std::move(name), ValueKind::NumberList);
}
ParameterSpec string_list(std::string name) {
    return make(std::move(name), ValueKind::StringList);
}
ParameterSpec object(std::string name, std::vector<ParameterSpec> members) {
    ParameterSpec spec = make(std::move(name), ValueKind::Object);
    spec.members = std::move(members);
    return spec;
}
ParameterSpec object_list(std::string name, std::vector<ParameterSpec> members) {
    ParameterSpec spec = make(std::move(name), ValueKind::ObjectList);
    spec.members = std::move(members);
    return spec;
}
ParameterSpec plugin(std::string name, std::string category) {
    ParameterSpec spec = make(std::move(name), ValueKind::Plugin);
    spec.category = std::move(category);
    return spec;
}
ParameterSpec plugin_list(std::string name, std::string category) {
    ParameterSpec spec = make(std::move(name), ValueKind::PluginList);
    spec.category = std::move(category);
    return spec;
}

Eigen::Vector3d Parameters::vector3(const std::string& name) const {
    const Json& v = values_.at(name);
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < v.size() && i < 3; ++i)
        out[static_cast<int>(i)] = v[i].get<double>();
    return out;
}

}  // namespace swell
