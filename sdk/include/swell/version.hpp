// The SDK's version. A plugin is built against one SDK version; the core refuses
// a plugin whose ABI version or fingerprint (see abi.hpp) differs from its own.
#pragma once

#define SWELL_SDK_VERSION_MAJOR 0
#define SWELL_SDK_VERSION_MINOR 3
#define SWELL_SDK_VERSION_PATCH 0
#define SWELL_SDK_VERSION_STRING "0.3.0"

// Bumped whenever the layout of swell_plugin_descriptor or of any interface in
// this SDK changes in a way that breaks binary compatibility.
#define SWELL_PLUGIN_ABI_VERSION 3
