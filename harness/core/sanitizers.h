// Whether this build runs under AddressSanitizer (CI's sanitizer job).
// ASan reserves terabytes of address space for its shadow memory, so the
// workers' address-space limit (RLIMIT_AS) cannot apply under it.
#pragma once

namespace phongcheck {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

}  // namespace phongcheck
