#include "plugin/plugin_registry.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <set>

#include <nlohmann/json.hpp>

#include "errors.hpp"
#include "json/input_json.hpp"
#include "output/atomic_file.hpp"
#include "plugin/closest_match.hpp"
#include "swell/abi.hpp"

namespace swell {

namespace fs = std::filesystem;

namespace {

constexpr const char* manifest_extension = ".swell-plugin";

fs::path executable_directory() {
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe.parent_path();
}

// Collects the types a library registers, refusing a second registration of
// the same name within one library.
class CollectingRegistrar : public Registrar {
  public:
    explicit CollectingRegistrar(std::string library) : library_(std::move(library)) {}
    void add_type(TypeInfo info) override {
        for (const auto& t : collected)
            if (t.category == info.category && t.name == info.name)
                throw InputError("plugin library " + library_ + " registers " + info.category +
                                 " type '" + info.name + "' twice");
        if (!info.factory)
            throw InputError("plugin library " + library_ + " registers " + info.category +
                             " type '" + info.name + "' without a factory");
        collected.push_back(std::move(info));
    }
    std::vector<TypeInfo> collected;

  private:
    std::string library_;
};

}  // namespace

PluginRegistry::PluginRegistry(std::vector<fs::path> search_path)
    : search_path_(std::move(search_path)) {}

// Libraries are opened with RTLD_NODELETE and never closed: objects they made
// may outlive the registry (and their vtables live in the library).
PluginRegistry::~PluginRegistry() = default;

std::vector<fs::path> PluginRegistry::default_search_path() {
    std::vector<fs::path> path;
    if (const char* env = std::getenv("SWELL_PLUGIN_PATH")) {
        std::string list = env;
        std::size_t start = 0;
        while (start <= list.size()) {
            std::size_t end = list.find(':', start);
            if (end == std::string::npos)
                end = list.size();
            if (end > start)
                path.emplace_back(list.substr(start, end - start));
            start = end + 1;
        }
    }
    fs::path exe_dir = executable_directory();
    if (!exe_dir.empty())
        path.push_back((exe_dir / ".." / "lib" / "swell" / "plugins").lexically_normal());
    return path;
}

void PluginRegistry::scan_manifests() {
    if (scanned_)
        return;
    scanned_ = true;
    for (const fs::path& dir : search_path_) {
        std::error_code ec;
        if (!fs::is_directory(dir, ec))
            continue;
        std::vector<fs::path> files;
        for (const auto& entry : fs::directory_iterator(dir, ec))
            if (entry.path().extension() == manifest_extension)
                files.push_back(entry.path());
        std::sort(files.begin(), files.end());  // a stable order, whatever the file system's
        for (const fs::path& file : files) {
            const std::optional<std::string> text = read_whole_file(file);
            nlohmann::json manifest;
            const bool read = text && !read_input_json(*text, manifest);
            if (!read || !manifest.is_object() || !manifest.contains("library") ||
                !manifest["library"].is_string() || !manifest.contains("provides") ||
                !manifest["provides"].is_object())
                throw InputError("plugin manifest " + file.string() +
                                 " is not valid: expected {\"library\": FILE, \"provides\": "
                                 "{CATEGORY: [TYPE, ...]}}");
            ManifestEntry entry{file, file.parent_path() / manifest["library"].get<std::string>()};
            manifests_.push_back(entry);
            for (const auto& [category, names] : manifest["provides"].items()) {
                if (!names.is_array())
                    throw InputError("plugin manifest " + file.string() + ": provides/" + category +
                                     " must be an array of type names");
                for (const auto& n : names)
                    index_[{category, n.get<std::string>()}].push_back(entry);
            }
        }
    }
}

std::vector<std::string> PluginRegistry::known_types(const std::string& category) const {
    const_cast<PluginRegistry*>(this)->scan_manifests();
    std::set<std::string> names;
    for (const auto& [key, entries] : index_)
        if (category.empty() || key.first == category)
            names.insert(key.second);
    for (const auto& [cat, by_name] : types_)
        if (category.empty() || cat == category)
            for (const auto& [n, info] : by_name)
                names.insert(n);
    return {names.begin(), names.end()};
}

void PluginRegistry::load_library(const ManifestEntry& entry) {
    for (const auto& lib : loaded_)
        if (fs::equivalent(lib.file, entry.library))
            return;
    const std::string file = entry.library.string();
    std::error_code ec;
    if (!fs::exists(entry.library, ec))
        throw InputError("plugin library " + file + " (named by manifest " +
                         entry.manifest.string() + ") not found");
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (!handle) {
        const char* why = dlerror();
        throw InputError("cannot load plugin library " + file + ": " +
                         (why ? why : "unknown error"));
    }
    using Entry = const swell_plugin_descriptor* (*)();
    dlerror();
    auto entry_point = reinterpret_cast<Entry>(dlsym(handle, "swell_plugin_entry"));
    if (!entry_point)
        throw InputError(file +
                         " is not a swell plugin: it has no 'swell_plugin_entry' symbol "
                         "(define one with SWELL_PLUGIN from <swell/abi.hpp>)");
    const swell_plugin_descriptor* d = entry_point();
    if (!d)
        throw InputError(file + " is not a swell plugin: swell_plugin_entry returned null");
    if (d->struct_size < sizeof(swell_plugin_descriptor))
        throw InputError("plugin " + file + " has a descriptor of " +
                         std::to_string(d->struct_size) + " bytes; this core needs " +
                         std::to_string(sizeof(swell_plugin_descriptor)) +
                         " (rebuild the plugin against SDK " SWELL_SDK_VERSION_STRING ")");
    if (d->abi_version != SWELL_PLUGIN_ABI_VERSION)
        throw InputError("plugin " + file + " was built for plugin ABI " +
                         std::to_string(d->abi_version) + ", this core has ABI " +
                         std::to_string(SWELL_PLUGIN_ABI_VERSION) +
                         " (rebuild the plugin against SDK " SWELL_SDK_VERSION_STRING ")");
    const std::string fingerprint = d->fingerprint ? d->fingerprint : "(null)";
    if (fingerprint != SWELL_ABI_FINGERPRINT)
        throw InputError("plugin " + file + " was built with '" + fingerprint +
                         "' but this core has '" SWELL_ABI_FINGERPRINT
                         "' (rebuild the plugin against the installed SDK)");
    if (!d->register_all)
        throw InputError("plugin " + file + " has no register function");

    const std::string lib_name = d->library_name ? d->library_name : "?";
    CollectingRegistrar registrar(file);
    try {
        d->register_all(registrar);
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        throw InputError("plugin " + file + " failed while registering its types: " + e.what());
    } catch (...) {
        throw InputError("plugin " + file +
                         " failed while registering its types (unknown exception)");
    }

    // What the library registered must be what its manifest promised, or the
    // lazy look-up would load the wrong library for a type.
    std::set<std::pair<std::string, std::string>> promised, registered;
    for (const auto& [key, entries] : index_)
        for (const auto& e : entries)
            if (e.manifest == entry.manifest)
                promised.insert(key);
    for (const auto& t : registrar.collected)
        registered.insert({t.category, t.name});
    if (promised != registered) {
        std::vector<std::string> missing, extra;
        for (const auto& k : promised)
            if (!registered.count(k))
                missing.push_back(k.first + " " + k.second);
        for (const auto& k : registered)
            if (!promised.count(k))
                extra.push_back(k.first + " " + k.second);
        throw InputError("plugin " + file + " does not match its manifest " +
                         entry.manifest.string() +
                         ": promised but not registered: " + join_names(missing) +
                         "; registered but not promised: " + join_names(extra));
    }
    for (auto& t : registrar.collected) {
        if (types_[t.category].count(t.name)) {
            const LoadedLibrary* other = library_of(t.category, t.name);
            throw InputError("duplicate " + t.category + " type '" + t.name + "': registered by " +
                             (other ? other->file.string() : std::string("?")) + " and by " + file);
        }
    }
    loaded_.push_back(
        LoadedLibrary{entry.library, lib_name, d->library_version ? d->library_version : ""});
    for (auto& t : registrar.collected) {
        type_library_[{t.category, t.name}] = loaded_.size() - 1;
        std::string category = t.category, name = t.name;
        types_[category].emplace(name, std::move(t));
    }
}

const TypeInfo& PluginRegistry::type(const std::string& category, const std::string& name) {
    if (auto c = types_.find(category); c != types_.end())
        if (auto t = c->second.find(name); t != c->second.end())
            return t->second;
    scan_manifests();
    auto it = index_.find({category, name});
    if (it == index_.end()) {
        std::vector<std::string> known = known_types(category);
        std::string message =
            "unknown " + category + " type '" + name + "'; known: " + join_names(known);
        if (auto near = closest_match(name, known))
            message += "; did you mean '" + *near + "'?";
        std::string searched;
        for (const auto& p : search_path_)
            searched += (searched.empty() ? "" : ", ") + p.string();
        message += " (plugin folders searched: " + (searched.empty() ? "none" : searched) + ")";
        throw InputError(message);
    }
    if (it->second.size() > 1) {
        std::string where;
        for (const auto& e : it->second)
            where += (where.empty() ? "" : " and ") + e.library.string();
        throw InputError("duplicate " + category + " type '" + name + "': provided by " + where +
                         "; remove one of them from the plugin search path");
    }
    load_library(it->second.front());
    return types_.at(category).at(name);
}

void PluginRegistry::load_all() {
    scan_manifests();
    for (const auto& [key, entries] : index_)
        if (entries.size() > 1)
            type(key.first, key.second);  // throws the duplicate error
    for (const auto& entry : manifests_)
        load_library(entry);
}

const LoadedLibrary* PluginRegistry::library_of(const std::string& category,
                                                const std::string& name) const {
    auto it = type_library_.find({category, name});
    return it == type_library_.end() ? nullptr : &loaded_[it->second];
}

PluginOrigin PluginRegistry::origin(const std::string& category, const std::string& name,
                                    const std::string& pointer) const {
    const LoadedLibrary* lib = library_of(category, name);
    return PluginOrigin{category, name, pointer, lib ? lib->file : std::filesystem::path()};
}

std::unique_ptr<PluginObject> PluginRegistry::create_object(const std::string& category,
                                                            const std::string& name,
                                                            const Parameters& parameters,
                                                            const PluginContext& context) {
    const TypeInfo& info = type(category, name);
    // The caller names the place in the scene (its message starts with it).
    const std::string who = origin(category, name, "").describe();
    std::unique_ptr<PluginObject> object;
    try {
        object = info.factory(parameters, context);
    } catch (...) {
        throw InputError(who + " refused its parameters: " + current_exception_text());
    }
    if (!object)
        throw InputError(who + ": the factory returned no object");
    return object;
}

}  // namespace swell
