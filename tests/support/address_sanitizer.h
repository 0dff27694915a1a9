// Whether this test binary (and so the programs of its build) runs under
// AddressSanitizer, which reserves more address space than any `ulimit -v`
// test leaves: such tests skip themselves when it does.
#pragma once

namespace wtex_test {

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

}  // namespace wtex_test
