#include "scene/scene_validator.hpp"

#include <set>

#include "plugin/closest_match.hpp"

namespace swell {

void SceneValidator::expected(const ParameterSpec& spec, const Json& found,
                              const std::string& pointer) {
    source_.fail(pointer, "expected " + spec.expectation() + ", found " + describe_found(found));
}

void SceneValidator::check_range(const Json& found, const ParameterSpec& spec,
                                 const std::string& pointer) {
    const double v = found.get<double>();
    bool ok = true;
    if (spec.minimum)
        ok = ok && (spec.minimum_exclusive ? v > *spec.minimum : v >= *spec.minimum);
    if (spec.maximum)
        ok = ok && (spec.maximum_exclusive ? v < *spec.maximum : v <= *spec.maximum);
    if (!ok) {
        source_.fail(pointer, "expected " + spec.expectation() + ", found " +
                                  describe_found(found) + " (out of range)");
    }
}

Json SceneValidator::object(const Json& value, const std::vector<ParameterSpec>& members,
                            const std::string& pointer, const std::string& what) {
    if (!value.is_object())
        source_.fail(pointer, "expected an object" + what + ", found " + describe_found(value));
    std::vector<std::string> names;
    for (const auto& m : members)
        names.push_back(m.name);
    for (const auto& [key, v] : value.items()) {
        bool known = false;
        for (const auto& m : members)
            known = known || m.name == key;
        if (!known) {
            std::string message =
                "unknown key '" + key + "'" + what + "; valid keys: " + join_names(names);
            if (auto near = closest_match(key, names))
                message += "; did you mean '" + *near + "'?";
            source_.fail(pointer + "/" + escape_pointer_token(key), message, /*at_key=*/true);
        }
    }
    Json resolved = Json::object();
    for (const auto& m : members) {
        const std::string child = pointer + "/" + escape_pointer_token(m.name);
        if (value.contains(m.name)) {
            resolved[m.name] = this->value(value.at(m.name), m, child);
        } else if (m.presence == Presence::Required) {
            source_.fail(pointer, "missing required key '" + m.name + "'" + what + " (expected " +
                                      m.expectation() +
                                      (m.unit.empty() ? "" : " [" + m.unit + "]") + ")");
        } else if (m.presence == Presence::Defaulted) {
            resolved[m.name] = this->value(m.default_json, m, child);
        }
    }
    return resolved;
}

Json SceneValidator::plugin(const Json& value, const ParameterSpec& spec,
                            const std::string& pointer) {
    if (!value.is_object() || !value.contains("type"))
        source_.fail(pointer,
                     "expected " + spec.expectation() + ", found " + describe_found(value));
    const Json& type = value.at("type");
    if (!type.is_string())
        source_.fail(pointer + "/type", "expected the name of a " + spec.category +
                                            " type, found " + describe_found(type));
    const std::string name = type.get<std::string>();
    const TypeInfo* info = nullptr;
    try {
        info = &registry_.type(spec.category, name);
    } catch (const SceneError&) {
        throw;
    } catch (const InputError& e) {
        source_.fail(pointer + "/type", e.what());
    }
    Json members = value;
    members.erase("type");
    Json resolved =
        object(members, info->parameters, pointer, " for " + spec.category + " '" + name + "'");
    resolved["type"] = name;
    return resolved;
}

Json SceneValidator::value(const Json& v, const ParameterSpec& spec, const std::string& pointer) {
    auto numbers = [&](std::size_t required_length) {
        // A single number stands for a vector with every component equal (used by defaults).
        Json array = v.is_number() && spec.kind == ValueKind::Vector
                         ? Json(std::vector<double>(required_length, v.get<double>()))
                         : v;
        if (!array.is_array())
            expected(spec, v, pointer);
        if (required_length && array.size() != required_length)
            source_.fail(pointer, "expected " + spec.expectation() + " (" +
                                      std::to_string(required_length) + "), found " +
                                      std::to_string(array.size()) + " values");
        for (std::size_t i = 0; i < array.size(); ++i) {
            const std::string item = pointer + "/" + std::to_string(i);
            if (!array[i].is_number() || array[i].is_boolean())
                source_.fail(item, "expected a number, found " + describe_found(array[i]));
            check_range(array[i], spec, item);
        }
        return array;
    };

    switch (spec.kind) {
        case ValueKind::Number:
            if (!v.is_number())
                expected(spec, v, pointer);
            check_range(v, spec, pointer);
            return v;
        case ValueKind::Integer:
            if (!v.is_number_integer())
                expected(spec, v, pointer);
            check_range(v, spec, pointer);
            return v;
        case ValueKind::Boolean:
            if (!v.is_boolean())
                expected(spec, v, pointer);
            return v;
        case ValueKind::String:
            if (!v.is_string())
                expected(spec, v, pointer);
            return v;
        case ValueKind::Choice: {
            if (!v.is_string())
                expected(spec, v, pointer);
            const std::string s = v.get<std::string>();
            for (const auto& c : spec.choices)
                if (c == s)
                    return v;
            std::string message = "expected " + spec.expectation() + ", found " + describe_found(v);
            if (auto near = closest_match(s, spec.choices))
                message += "; did you mean '" + *near + "'?";
            source_.fail(pointer, message);
        }
        case ValueKind::Vector:
            return numbers(spec.length ? static_cast<std::size_t>(spec.length)
                                       : static_cast<std::size_t>(dimension_));
        case ValueKind::NumberList:
            return numbers(0);
        case ValueKind::StringList:
            if (!v.is_array())
                expected(spec, v, pointer);
            for (std::size_t i = 0; i < v.size(); ++i)
                if (!v[i].is_string())
                    source_.fail(pointer + "/" + std::to_string(i),
                                 "expected a string, found " + describe_found(v[i]));
            return v;
        case ValueKind::Object:
            return object(v, spec.members, pointer);
        case ValueKind::ObjectList: {
            if (!v.is_array())
                expected(spec, v, pointer);
            Json out = Json::array();
            for (std::size_t i = 0; i < v.size(); ++i)
                out.push_back(object(v[i], spec.members, pointer + "/" + std::to_string(i)));
            return out;
        }
        case ValueKind::Plugin:
            return plugin(v, spec, pointer);
        case ValueKind::PluginList: {
            if (!v.is_array())
                expected(spec, v, pointer);
            Json out = Json::array();
            for (std::size_t i = 0; i < v.size(); ++i)
                out.push_back(plugin(v[i], spec, pointer + "/" + std::to_string(i)));
            return out;
        }
    }
    expected(spec, v, pointer);
}

}  // namespace swell
