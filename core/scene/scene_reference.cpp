#include "scene/scene_reference.hpp"

#include <sstream>

#include "scene/scene_spec.hpp"

namespace swell {

namespace {

std::string default_text(const ParameterSpec& p) {
    switch (p.presence) {
        case Presence::Required:
            return "required";
        case Presence::Optional:
            return "optional";
        case Presence::Defaulted:
            if (p.kind == ValueKind::Vector && p.default_json.is_number())
                return "all " + p.default_json.dump();
            return p.default_json.dump();
    }
    return "";
}

Json schema_of(const ParameterSpec& p, const PluginRegistry& registry);

Json object_schema(const std::vector<ParameterSpec>& members, const PluginRegistry& registry) {
    Json s = {{"type", "object"}, {"additionalProperties", false}};
    Json properties = Json::object(), required = Json::array();
    for (const auto& m : members) {
        properties[m.name] = schema_of(m, registry);
        if (m.presence == Presence::Required)
            required.push_back(m.name);
    }
    s["properties"] = properties;
    if (!required.empty())
        s["required"] = required;
    return s;
}

Json plugin_schema(const std::string& category, const PluginRegistry& registry) {
    Json one_of = Json::array();
    if (auto it = registry.types().find(category); it != registry.types().end()) {
        for (const auto& [name, info] : it->second) {
            Json s = object_schema(info.parameters, registry);
            s["properties"]["type"] = {{"const", name}, {"description", info.summary}};
            Json required = s.value("required", Json::array());
            required.push_back("type");
            s["required"] = required;
            one_of.push_back(s);
        }
    }
    if (one_of.empty())
        return {{"type", "object"}, {"required", {"type"}}};
    return {{"oneOf", one_of}};
}

Json schema_of(const ParameterSpec& p, const PluginRegistry& registry) {
    Json s;
    auto bounds = [&](Json& t) {
        if (p.minimum)
            t[p.minimum_exclusive ? "exclusiveMinimum" : "minimum"] = *p.minimum;
        if (p.maximum)
            t[p.maximum_exclusive ? "exclusiveMaximum" : "maximum"] = *p.maximum;
    };
    switch (p.kind) {
        case ValueKind::Number:
            s = {{"type", "number"}};
            bounds(s);
            break;
        case ValueKind::Integer:
            s = {{"type", "integer"}};
            bounds(s);
            break;
        case ValueKind::Boolean:
            s = {{"type", "boolean"}};
            break;
        case ValueKind::String:
            s = {{"type", "string"}};
            break;
        case ValueKind::Choice:
            s = {{"enum", p.choices}};
            break;
        case ValueKind::Vector:
        case ValueKind::NumberList: {
            Json item = {{"type", "number"}};
            bounds(item);
            s = {{"type", "array"}, {"items", item}};
            if (p.kind == ValueKind::Vector) {
                s["minItems"] = p.length ? p.length : 2;
                s["maxItems"] = p.length ? p.length : 3;
            }
            break;
        }
        case ValueKind::StringList:
            s = {{"type", "array"}, {"items", {{"type", "string"}}}};
            break;
        case ValueKind::Object:
            s = object_schema(p.members, registry);
            break;
        case ValueKind::ObjectList:
            s = {{"type", "array"}, {"items", object_schema(p.members, registry)}};
            break;
        case ValueKind::Plugin:
            s = plugin_schema(p.category, registry);
            break;
        case ValueKind::PluginList:
            s = {{"type", "array"}, {"items", plugin_schema(p.category, registry)}};
            break;
    }
    std::string description = p.text;
    if (!p.unit.empty())
        description += " [" + p.unit + "]";
    if (!description.empty())
        s["description"] = description;
    if (p.presence == Presence::Defaulted &&
        !(p.kind == ValueKind::Vector && p.default_json.is_number()))
        s["default"] = p.default_json;
    return s;
}

void markdown_rows(std::ostringstream& out, const std::vector<ParameterSpec>& members,
                   const std::string& prefix) {
    for (const auto& m : members) {
        const std::string path = prefix + "/" + m.name;
        std::string kind = to_string(m.kind);
        if (m.kind == ValueKind::Plugin || m.kind == ValueKind::PluginList)
            kind += " (" + m.category + ")";
        if (m.kind == ValueKind::Choice)
            kind = m.expectation();
        out << "| `" << path << "` | " << kind << " | " << m.unit << " | " << default_text(m)
            << " | " << m.range_text() << " | " << m.text << " |\n";
        if (m.kind == ValueKind::Object)
            markdown_rows(out, m.members, path);
        if (m.kind == ValueKind::ObjectList)
            markdown_rows(out, m.members, path + "/N");
    }
}

}  // namespace

Json scene_json_schema(const PluginRegistry& registry) {
    Json s = object_schema(scene_members(), registry);
    s["$schema"] = "https://json-schema.org/draft/2020-12/schema";
    s["title"] = "swell scene";
    s["description"] = "A swell scene (format " + std::to_string(scene_format_version) +
                       "); generated by `swell schema` from the declared parameters.";
    return s;
}

std::string scene_reference_markdown(const PluginRegistry& registry) {
    std::ostringstream out;
    out << "# The scene language\n\n"
        << "<!-- Generated by `swell docs` from the parameters declared in the code; do not edit. "
           "A test fails when this file and the code disagree. -->\n\n"
        << "A scene is one JSON object. Units are SI. Unknown keys are errors. Vectors have one "
           "component per dimension. `--set /json/pointer=value` overrides any value; "
           "`swell validate` checks a scene and the run folder's `scene.resolved.json` shows it "
           "with every default filled in.\n\n"
        << "## Core keys\n\n"
        << "| key | kind | unit | default | range | meaning |\n|---|---|---|---|---|---|\n";
    markdown_rows(out, scene_members(), "");
    for (const auto& [category, types] : registry.types()) {
        out << "\n## Plugin category `" << category << "`\n";
        for (const auto& [name, info] : types) {
            out << "\n### `" << name << "`\n\n" << info.summary << "\n\n";
            if (info.parameters.empty()) {
                out << "No parameters.\n";
                continue;
            }
            out << "| key | kind | unit | default | range | meaning |\n|---|---|---|---|---|---|\n";
            markdown_rows(out, info.parameters, "");
        }
    }
    return out.str();
}

std::string describe_type(const TypeInfo& type, const std::string& library) {
    std::ostringstream out;
    out << type.category << " '" << type.name << "' (" << library << ")\n  " << type.summary
        << "\n";
    if (type.parameters.empty())
        out << "  no parameters\n";
    for (const auto& p : type.parameters) {
        out << "  " << p.name << ": " << p.expectation();
        if (!p.unit.empty())
            out << " [" << p.unit << "]";
        out << ", " << (p.presence == Presence::Defaulted ? "default " : "") << default_text(p)
            << "\n";
        if (!p.text.empty())
            out << "      " << p.text << "\n";
    }
    return out.str();
}

}  // namespace swell
