// Finds, loads and checks plugin libraries, and makes objects of their types.
//
// Libraries are found through manifests: a file NAME.swell-plugin (JSON) next
// to the library, written by the build (swell_add_plugin in CMake), that says
// which types the library provides. The registry reads every manifest on its
// search path, but dlopen()s a library only when a scene asks for one of its
// types, so a scene loads only the plugins it names.
//
// Search path, first to last: the scene's "plugin_paths", SWELL_PLUGIN_PATH
// (colon-separated), and the plugin folder next to the swell executable
// (../lib/swell/plugins).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "errors.hpp"
#include "plugin/plugin_fault.hpp"
#include "swell/registrar.hpp"

namespace swell {

struct LoadedLibrary {
    std::filesystem::path file;
    std::string name;
    std::string version;
};

class PluginRegistry {
  public:
    explicit PluginRegistry(std::vector<std::filesystem::path> search_path);
    ~PluginRegistry();
    PluginRegistry(const PluginRegistry&) = delete;
    PluginRegistry& operator=(const PluginRegistry&) = delete;

    // The default search path: SWELL_PLUGIN_PATH, then the executable's plugin folder.
    static std::vector<std::filesystem::path> default_search_path();

    // The type `name` of `category`, loading its library on first use. Throws
    // InputError naming what failed: unknown type (with the known ones and the
    // closest match), duplicate type, library not found, not a plugin, ABI mismatch.
    const TypeInfo& type(const std::string& category, const std::string& name);

    // Every type named by a manifest of `category` ("" for all), without loading.
    std::vector<std::string> known_types(const std::string& category) const;
    // Loads every library on the search path (for `swell plugins`).
    void load_all();
    // Types registered so far, by category then name.
    const std::map<std::string, std::map<std::string, TypeInfo>>& types() const { return types_; }
    const std::vector<LoadedLibrary>& loaded_libraries() const { return loaded_; }
    // The library a registered type came from.
    const LoadedLibrary* library_of(const std::string& category, const std::string& name) const;
    // Who an object of a registered type placed at `pointer` in the scene is,
    // for the messages about its faults.
    PluginOrigin origin(const std::string& category, const std::string& name,
                        const std::string& pointer) const;
    const std::vector<std::filesystem::path>& search_path() const { return search_path_; }

    // Makes an object and checks it implements the category's interface.
    // Exceptions of any type from the plugin's factory become InputError
    // naming the type and the library (the caller adds the place in the scene).
    template <class Interface>
    std::unique_ptr<Interface> create(const std::string& name, const Parameters& parameters,
                                      const PluginContext& context);

  private:
    struct ManifestEntry {
        std::filesystem::path manifest;
        std::filesystem::path library;
    };
    void scan_manifests();
    void load_library(const ManifestEntry& entry);
    std::unique_ptr<PluginObject> create_object(const std::string& category,
                                                const std::string& name,
                                                const Parameters& parameters,
                                                const PluginContext& context);

    std::vector<std::filesystem::path> search_path_;
    bool scanned_ = false;
    // (category, type) -> every manifest that claims it
    std::map<std::pair<std::string, std::string>, std::vector<ManifestEntry>> index_;
    std::vector<ManifestEntry> manifests_;
    std::vector<LoadedLibrary> loaded_;
    std::map<std::string, std::map<std::string, TypeInfo>> types_;
    std::map<std::pair<std::string, std::string>, std::size_t> type_library_;  // -> loaded_ index
};

template <class Interface>
std::unique_ptr<Interface> PluginRegistry::create(const std::string& name,
                                                  const Parameters& parameters,
                                                  const PluginContext& context) {
    std::unique_ptr<PluginObject> object =
        create_object(Interface::category_name, name, parameters, context);
    auto* typed = dynamic_cast<Interface*>(object.get());
    if (!typed)
        throw InputError(origin(Interface::category_name, name, "").describe() +
                         " does not implement the interface of its category");
    object.release();
    return std::unique_ptr<Interface>(typed);
}

}  // namespace swell
