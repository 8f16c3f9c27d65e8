#include "vk/loaded_modules.hpp"

#ifdef VEDUTE_SANITIZE_BUILD
// The executable's dlclose takes precedence over libc's for every library
// (the loader among them): modules stay loaded, their symbols stay known.
extern "C" int dlclose(void*) { return 0; }
#endif

namespace vedute::vk {

void keepLoadedModules() {}

}  // namespace vedute::vk
