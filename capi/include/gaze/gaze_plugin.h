/* gaze plugin ABI, version 0.1: everything a plugin needs, in one include.
 *
 * A plugin is a shared object that exports one data symbol, `gaze_plugin_entry`
 * (gaze_plugin_entry_t). The host loads it, checks `abi_version`, calls `init`, asks for the factory
 * GAZE_PLUGIN_FACTORY_ID, lists its component descriptors and creates components with a JSON
 * config. A component hands out interface tables by id (GAZE_UTILITY_ID, ...).
 *
 * Contracts, in the same order on every function: what it does; who owns the pointers and until
 * when; what it returns on failure; a thread tag:
 *   [main-thread]     the thread that loaded the plugin / created the component
 *   [instance-thread] any thread, but one at a time per component instance
 *   [thread-safe]     any thread, concurrently
 * No C++ exception may leave a plugin function; a fallible function returns a gaze_status_t and may
 * fill the caller-owned gaze_message_t. Memory never changes owner across the boundary: variable-size
 * outputs go to sinks owned by the caller, which copy what they keep. */
#ifndef GAZE_PLUGIN_H
#define GAZE_PLUGIN_H

#include "version.h"
#include "status.h"
#include "types.h"
#include "host.h"
#include "host/log.h"
#include "host/world.h"
#include "component.h"
#include "factory.h"
#include "entry.h"
#include "ext/utility.h"
#include "ext/grasp_synthesizer.h"
#include "ext/camera.h"
#include "ext/robot.h"

#endif
