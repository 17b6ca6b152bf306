#include "sweep/sweep_spec.hpp"

#include <cstdio>
#include <set>

#include "json/scene_source.hpp"
#include "output/atomic_file.hpp"
#include "scene/plain_name.hpp"

namespace swell {

namespace fs = std::filesystem;

namespace {

class SweepReader {
  public:
    explicit SweepReader(const SceneSource& source) : source_(source) {}

    // An object of pointer -> value at `where`.
    std::vector<SetOverride> overrides(const Json& object, const std::string& where) const {
        if (!object.is_object())
            source_.fail(where, "expected an object of /json/pointer: value, found " +
                                    describe_found(object));
        std::vector<SetOverride> out;
        for (const auto& [pointer, value] : object.items()) {
            const std::string at = where + "/" + token(pointer);
            check_pointer(pointer, at);
            out.push_back({pointer, value});
        }
        return out;
    }

    void check_pointer(const std::string& pointer, const std::string& at) const {
        bool ok = !pointer.empty() && pointer[0] == '/' && pointer.find("//") == std::string::npos;
        if (ok) {
            try {
                (void)Json::json_pointer(pointer);
            } catch (const Json::exception&) {
                ok = false;
            }
        }
        if (!ok)
            source_.fail(
                at,
                "expected a JSON pointer into the scene such as /time/end, found '" + pointer + "'",
                /*at_key=*/true);
    }

    // A key as a JSON pointer token (~ and / escaped), for messages.
    static std::string token(const std::string& key) {
        std::string out;
        for (const char c : key)
            out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
        return out;
    }

  private:
    const SceneSource& source_;
};

}  // namespace

SweepSpec parse_sweep(const std::string& file, const std::string& text) {
    SceneSource source;
    source.file = file;
    source.text = text;
    // Not const: operator[] of a const json asserts on a missing key.
    Json j = parse_json_text(file, text);
    source.locator = JsonLocator(text);
    const SweepReader read(source);
    if (!j.is_object())
        source.fail("", "expected the sweep to be an object, found " + describe_found(j));
    for (const auto& [key, value] : j.items())
        if (key != "scene" && key != "from" && key != "set" && key != "members" && key != "grid")
            source.fail("/" + SweepReader::token(key),
                        "unknown key '" + key + "'; valid keys: scene, from, set, members, grid",
                        /*at_key=*/true);

    SweepSpec spec;
    spec.file = file;
    if (!j.contains("scene"))
        source.fail("",
                    "missing required key 'scene' (the base scene file, relative to the "
                    "sweep file)");
    if (!j["scene"].is_string() || j["scene"].get<std::string>().empty())
        source.fail("/scene",
                    "expected the base scene's file name, found " + describe_found(j["scene"]));
    spec.scene = j["scene"].get<std::string>();
    if (spec.scene.is_relative())
        spec.scene = fs::path(file).parent_path() / spec.scene;
    if (j.contains("from")) {
        if (!j["from"].is_string() || j["from"].get<std::string>().empty())
            source.fail("/from", "expected the checkpoint file every member starts from, found " +
                                     describe_found(j["from"]));
        spec.from = j["from"].get<std::string>();
        if (spec.from.is_relative())
            spec.from = fs::path(file).parent_path() / spec.from;
    }

    const std::vector<SetOverride> common =
        j.contains("set") ? read.overrides(j["set"], "/set") : std::vector<SetOverride>{};
    if (j.contains("members") == j.contains("grid"))
        source.fail("", std::string("expected exactly one of 'members' (a list) and 'grid' (an "
                                    "object of pointer: [values]), found ") +
                            (j.contains("members") ? "both" : "neither"));

    if (j.contains("members")) {
        const Json& members = j["members"];
        if (!members.is_array() || members.empty())
            source.fail("/members",
                        "expected a non-empty list of members, found " + describe_found(members));
        for (std::size_t k = 0; k < members.size(); ++k) {
            const std::string at = "/members/" + std::to_string(k);
            const Json& m = members[k];
            if (!m.is_object())
                source.fail(at, "expected an object {\"name\": ..., \"set\": {...}}, found " +
                                    describe_found(m));
            for (const auto& [key, value] : m.items())
                if (key != "name" && key != "set")
                    source.fail(at + "/" + SweepReader::token(key),
                                "unknown key '" + key + "'; valid keys: name, set",
                                /*at_key=*/true);
            SweepMember member;
            member.pointer = at;
            char fallback[32];
            std::snprintf(fallback, sizeof fallback, "member_%03zu", k);
            member.name = fallback;
            if (m.contains("name")) {
                if (!m["name"].is_string() || !is_plain_name(m["name"].get<std::string>()))
                    source.fail(at + "/name", std::string("expected a folder name of ") +
                                                  plain_name_rule + ", found " +
                                                  describe_found(m["name"]));
                member.name = m["name"].get<std::string>();
            }
            member.overrides = common;
            if (m.contains("set"))
                for (auto& o : read.overrides(m["set"], at + "/set"))
                    member.overrides.push_back(std::move(o));
            spec.members.push_back(std::move(member));
        }
    } else {
        const Json& grid = j["grid"];
        if (!grid.is_object() || grid.empty())
            source.fail("/grid", "expected an object of /json/pointer: [values, ...], found " +
                                     describe_found(grid));
        std::vector<std::pair<std::string, const Json*>>
            axes;  // alphabetical (a JSON object's order)
        for (const auto& [pointer, values] : grid.items()) {
            const std::string at = "/grid/" + SweepReader::token(pointer);
            read.check_pointer(pointer, at);
            if (!values.is_array() || values.empty())
                source.fail(at,
                            "expected a non-empty list of values, found " + describe_found(values));
            axes.emplace_back(pointer, &values);
        }
        std::size_t count = 1;
        for (const auto& [pointer, values] : axes) {
            count *= values->size();
            if (count > 10000)
                source.fail("/grid", "expected at most 10000 members, found a grid of more");
        }
        for (std::size_t k = 0; k < count; ++k) {
            SweepMember member;
            char name[32];
            std::snprintf(name, sizeof name, "member_%03zu", k);
            member.name = name;
            member.pointer = "/grid";
            member.overrides = common;
            // k as a mixed-radix number, the last axis its fastest digit.
            std::size_t rest = k;
            std::vector<SetOverride> own(axes.size());
            for (std::size_t a = axes.size(); a-- > 0;) {
                const Json& values = *axes[a].second;
                own[a] = {axes[a].first, values[rest % values.size()]};
                rest /= values.size();
            }
            for (auto& o : own)
                member.overrides.push_back(std::move(o));
            spec.members.push_back(std::move(member));
        }
    }

    for (auto& m : spec.members) {
        m.place = file;
        if (const auto p = source.locator.value(m.pointer))
            m.place += ":" + std::to_string(p->line) + ":" + std::to_string(p->column);
        m.place += ": " + m.pointer;
    }
    std::set<std::string> names;
    for (const auto& m : spec.members)
        if (!names.insert(m.name).second)
            source.fail(m.pointer + "/name",
                        "expected each member's name once, found '" + m.name + "' again");
    return spec;
}

SweepSpec load_sweep(const std::string& file) {
    const std::optional<std::string> text = read_whole_file(file);
    if (!text)
        throw InputError("cannot read sweep " + file + ": no such file or not readable");
    return parse_sweep(file, *text);
}

}  // namespace swell
