#pragma once
// Under AddressSanitizer, keeps the Vulkan driver, the layers and LLVM mapped
// until the process exits. The loader unloads them when the instance goes,
// and LeakSanitizer, which reports at exit, then sees their allocations as
// "<unknown module>": tests/sanitizer/lsan.supp could not name them. Does
// nothing in other builds.
namespace phongc::run_detail {

void keep_driver_libraries_loaded();

}  // namespace phongc::run_detail
