#include "scene/scene_loader.hpp"

#include <algorithm>
#include <vector>

#include "json/input_json.hpp"
#include "output/atomic_file.hpp"
#include "scene/placement_check.hpp"
#include "scene/plain_name.hpp"
#include "scene/point_estimate.hpp"
#include "scene/scene_spec.hpp"
#include "scene/scene_validator.hpp"

namespace swell {

namespace fs = std::filesystem;

namespace {
// Whether text is valid UTF-8 (JSON's encoding): a key or a string value that
// is not cannot be written back into messages or the resolved scene.
bool valid_utf8(const std::string& text) {
    try {
        (void)Json(text).dump();
        return true;
    } catch (const Json::type_error&) {
        return false;
    }
}
}  // namespace

SetOverride parse_set_override(const std::string& argument) {
    // Found by fuzzing: a byte that is not UTF-8 made a later message throw.
    if (!valid_utf8(argument))
        throw InputError("bad --set: the argument is not valid UTF-8 text");
    const std::size_t eq = argument.find('=');
    if (argument.empty() || argument[0] != '/' || eq == std::string::npos || eq == 1)
        throw InputError("bad --set '" + argument +
                         "': expected /json/pointer=value, e.g. --set /time/end=2.5");
    SetOverride o;
    o.pointer = argument.substr(0, eq);
    const std::string text = argument.substr(eq + 1);
    try {
        (void)Json::json_pointer(o.pointer);
    } catch (const Json::exception& e) {
        throw InputError("bad --set '" + argument + "': '" + o.pointer + "' is not a JSON pointer");
    }
    // Text that is not JSON is a string; JSON too deep or with a key twice
    // is refused like a scene file's.
    const std::optional<JsonFault> fault = read_input_json(text, o.value);
    if (fault && fault->kind == JsonFault::Kind::syntax)
        o.value = text;
    else if (fault)
        throw InputError("bad --set " + o.pointer + ": expected a value without " +
                         (fault->kind == JsonFault::Kind::too_deep
                              ? "nesting deeper than " + std::to_string(max_json_depth) + " levels"
                              : std::string("a key twice in one object")) +
                         ", found " + fault->describe());
    return o;
}

namespace {

void apply_override_unchecked(Json& scene, const SetOverride& o);

// Any pointer the JSON library cannot follow or create (an empty token in the
// middle, "/a//b", say) is bad input like the others (found by fuzzing).
void apply_override(Json& scene, const SetOverride& o) {
    // A pointer makes one level of objects per token where the scene has
    // none: bounded like any input's nesting (see input_json.hpp).
    const auto levels = std::count(o.pointer.begin(), o.pointer.end(), '/');
    if (levels > max_json_depth)
        throw InputError("bad --set " + o.pointer.substr(0, 40) +
                         "...: expected a pointer of at most " + std::to_string(max_json_depth) +
                         " levels, found " + std::to_string(levels));
    try {
        apply_override_unchecked(scene, o);
    } catch (const Json::exception& e) {
        throw InputError("bad --set " + o.pointer + ": the scene has no place there (" +
                         std::string(e.what()) + ")");
    }
}

void apply_override_unchecked(Json& scene, const SetOverride& o) {
    Json::json_pointer pointer(o.pointer);
    Json::json_pointer parent = pointer.parent_pointer();
    const std::string last = pointer.back();
    // A section the file leaves out (it takes its defaults) is created as an
    // empty object, so that --set /checks/max_density_ratio=2 works on any
    // scene; the validator then judges the keys. Inside arrays nothing is made up.
    Json::json_pointer existing = parent;
    while (!scene.contains(existing))
        existing = existing.parent_pointer();
    if (existing != parent) {
        if (!scene[existing].is_object())
            throw InputError("bad --set " + o.pointer + ": the scene has nothing at " +
                             (parent.empty() ? std::string("/") : parent.to_string()));
        // Level by level, as objects: the JSON library would make a numeric
        // token an array index and grow the array to it ("/5/3333333333" asked
        // for terabytes; found by fuzzing).
        std::vector<std::string> missing;
        for (Json::json_pointer p = parent; p != existing; p = p.parent_pointer())
            missing.push_back(p.back());
        Json* node = &scene[existing];
        for (auto token = missing.rbegin(); token != missing.rend(); ++token)
            node = &((*node)[*token] = Json::object());
    }
    Json& container = scene[parent];
    if (container.is_object()) {
        container[last] = o.value;
    } else if (container.is_array()) {
        std::size_t index = 0;
        try {
            std::size_t used = 0;
            index = std::stoul(last, &used);
            if (used != last.size())
                throw std::invalid_argument(last);
        } catch (const std::exception&) {
            throw InputError("bad --set " + o.pointer + ": '" + last +
                             "' is not an index of the array at " + parent.to_string());
        }
        if (index >= container.size())
            throw InputError("bad --set " + o.pointer + ": index " + last + " is past the end of " +
                             parent.to_string() + " (" + std::to_string(container.size()) +
                             " items)");
        container[index] = o.value;
    } else {
        throw InputError("bad --set " + o.pointer + ": " + parent.to_string() + " is " +
                         describe_found(container) + ", not an object or an array");
    }
}

void check_box(const SceneSource& source, const Json& box, const std::string& pointer,
               int dimension) {
    for (int d = 0; d < dimension; ++d) {
        if (box["max"][d].get<double>() <= box["min"][d].get<double>())
            source.fail(pointer + "/max/" + std::to_string(d),
                        "expected max > min along axis " + std::to_string(d) + ", found max " +
                            box["max"][d].dump() + " <= min " + box["min"][d].dump());
    }
}

// Rules that involve more than one value.
void check_consistency(const SceneSource& source, const Json& scene, int dimension) {
    check_box(source, scene["domain"], "/domain", dimension);
    if (scene.contains("fluid"))
        for (std::size_t i = 0; i < scene["fluid"]["blocks"].size(); ++i)
            check_box(source, scene["fluid"]["blocks"][i], "/fluid/blocks/" + std::to_string(i),
                      dimension);
    for (const char* walls : {"walls", "tanks"}) {
        for (std::size_t i = 0; i < scene[walls].size(); ++i) {
            const std::string pointer = std::string("/") + walls + "/" + std::to_string(i);
            check_box(source, scene[walls][i], pointer, dimension);
            if (!scene.contains("fluid"))
                source.fail(pointer, std::string(walls) +
                                         " take their point spacing from /fluid/spacing, but the "
                                         "scene has no /fluid");
        }
    }
    for (std::size_t i = 0; i < scene["probes"]["surface"].size(); ++i)
        check_box(source, scene["probes"]["surface"][i], "/probes/surface/" + std::to_string(i),
                  dimension);
    for (std::size_t b = 0; b < scene["bodies"].size(); ++b) {
        const std::string pointer = "/bodies/" + std::to_string(b);
        if (!scene.contains("fluid"))
            source.fail(
                pointer,
                "bodies take their point spacing from /fluid/spacing, but the scene has no /fluid");
        const Json& boxes = scene["bodies"][b]["boxes"];
        if (boxes.empty())
            source.fail(pointer + "/boxes", "expected at least one box, found none");
        for (std::size_t k = 0; k < boxes.size(); ++k)
            check_box(source, boxes[k], pointer + "/boxes/" + std::to_string(k), dimension);
        const Json& rotation = scene["bodies"][b]["rotation_degrees"];
        if (dimension == 2 && (rotation[0].get<double>() != 0 || rotation[1].get<double>() != 0))
            source.fail(pointer + "/rotation_degrees",
                        "expected a rotation about z only in 2D, found " + rotation.dump());
        const Json& spin = scene["bodies"][b]["angular_velocity"];
        if (dimension == 2 && (spin[0].get<double>() != 0 || spin[1].get<double>() != 0))
            source.fail(pointer + "/angular_velocity",
                        "expected a rotation about z only in 2D, found " + spin.dump());
    }
    const double step = scene["time"]["step"].get<double>(),
                 end = scene["time"]["end"].get<double>();
    if (step > end)
        source.fail("/time/step", "expected a time step no longer than /time/end (" +
                                      scene["time"]["end"].dump() + "), found " +
                                      scene["time"]["step"].dump());
}

}  // namespace

LoadedScene load_scene_text(const std::string& file, const std::string& text,
                            const std::vector<SetOverride>& overrides) {
    LoadedScene scene;
    scene.source.file = file;
    scene.source.text = text;
    scene.directory = fs::path(file).parent_path();

    // Not const: operator[] of a const json asserts on a missing key.
    Json raw = parse_json_text(file, text);
    scene.source.locator = JsonLocator(text);
    if (!raw.is_object())
        scene.source.fail("", "expected the scene to be an object, found " + describe_found(raw));

    for (const auto& o : overrides) {
        apply_override(raw, o);
        scene.source.set_pointers.push_back(o.pointer);
    }

    // The dimension and the plugin folders come first: vector lengths depend on
    // the one, and the plugin types can only be checked once the other is known.
    PluginRegistry bootstrap({});
    SceneValidator early(scene.source, bootstrap, 3);
    const auto& members = scene_members();
    auto member = [&](const std::string& name) -> const ParameterSpec& {
        for (const auto& m : members)
            if (m.name == name)
                return m;
        throw std::logic_error("no scene member " + name);
    };
    if (!raw.contains("dimension"))
        scene.source.fail("", "missing required key 'dimension' (expected 2 or 3)");
    scene.dimension = static_cast<int>(
        early.value(raw["dimension"], member("dimension"), "/dimension").get<long long>());

    std::vector<fs::path> search_path;
    if (raw.contains("plugin_paths")) {
        Json paths = early.value(raw["plugin_paths"], member("plugin_paths"), "/plugin_paths");
        for (std::size_t i = 0; i < paths.size(); ++i) {
            fs::path p = paths[i].get<std::string>();
            if (p.is_relative())
                p = scene.directory / p;
            std::error_code ec;
            if (!fs::is_directory(p, ec))
                scene.source.fail("/plugin_paths/" + std::to_string(i),
                                  "expected a folder of plugins, found no folder " + p.string());
            search_path.push_back(p);
        }
    }
    for (auto& p : PluginRegistry::default_search_path())
        search_path.push_back(p);
    scene.registry = std::make_unique<PluginRegistry>(search_path);

    SceneValidator validator(scene.source, *scene.registry, scene.dimension);
    scene.resolved = validator.object(raw, members, "");
    // The resolved scene lives in the run folder, away from the scene file:
    // its plugin folders are the absolute ones found here, so that running it
    // (or resuming the run) finds the same plugins.
    if (raw.contains("plugin_paths")) {
        Json absolute = Json::array();
        for (std::size_t i = 0; i < scene.resolved["plugin_paths"].size(); ++i)
            absolute.push_back(fs::absolute(search_path[i]).lexically_normal().string());
        scene.resolved["plugin_paths"] = absolute;
    }
    // The name makes the run folder runs/NAME: it must stay a plain name.
    if (!scene.resolved.contains("name"))
        scene.resolved["name"] = plain_name_from(fs::path(file).stem().string(), "scene");
    else if (!is_plain_name(scene.resolved["name"].get<std::string>()))
        scene.source.fail("/name", std::string("expected a name of ") + plain_name_rule +
                                       " (it names the run folder runs/NAME), found " +
                                       describe_found(scene.resolved["name"]));
    check_consistency(scene.source, scene.resolved, scene.dimension);
    // Before anything is allocated or written: a spacing a thousand times too
    // small, or a block outside the domain, is bad input like a typo.
    check_points_fit(scene.source, scene.resolved, scene.dimension);
    PlacementFindings placement = check_placement(scene.source, scene.resolved, scene.dimension);
    scene.warnings = std::move(placement.warnings);
    scene.notes = std::move(placement.notes);
    return scene;
}

LoadedScene load_scene(const std::string& file, const std::vector<SetOverride>& overrides) {
    const std::optional<std::string> text = read_whole_file(file);
    if (!text)
        throw InputError("cannot read scene " + file + ": no such file or not readable");
    return load_scene_text(file, *text, overrides);
}

}  // namespace swell
