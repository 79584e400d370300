// A plugin built against another plugin API version (as if from an older
// or newer hphs-sim): refused before its entry point runs.
#include <cstdlib>

#include "planner/common/plugin.h"

extern "C" __attribute__((visibility("default"))) int hphs_plugin_api_version() { return HPHS_PLUGIN_API_VERSION + 41; }
extern "C" __attribute__((visibility("default"))) void hphs_plugin_register(hphs::PluginRegistrar*) {
  std::abort();  // must never be called
}
