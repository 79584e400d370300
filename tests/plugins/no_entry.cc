// A plugin with an API version but no registration entry point.
#include "planner/common/plugin.h"

extern "C" __attribute__((visibility("default"))) int hphs_plugin_api_version() { return HPHS_PLUGIN_API_VERSION; }
