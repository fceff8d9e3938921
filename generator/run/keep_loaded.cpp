#include "run/keep_loaded.h"

#include <dlfcn.h>
#include <link.h>

#include <string_view>

#if defined(__SANITIZE_ADDRESS__)
#define PHONGC_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PHONGC_ASAN 1
#endif
#endif

namespace phongc::run_detail {

void keep_driver_libraries_loaded() {
#ifdef PHONGC_ASAN
  // The libraries tests/sanitizer/lsan.supp names, as the loader mapped them.
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void*) {
        const std::string_view path = info->dlpi_name != nullptr ? info->dlpi_name : "";
        for (std::string_view name : {"libvulkan_lvp.so", "libVkLayer_khronos_validation.so", "libLLVM-15.so"})
          if (path.find(name) != std::string_view::npos)
            // A reference that is never closed, on a library already loaded.
            dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
        return 0;
      },
      nullptr);
#endif
}

}  // namespace phongc::run_detail
