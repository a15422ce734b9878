// Compile-time options of the fused sweeps: withOption / withOptions.
#pragma once

#include <type_traits>

namespace wcmps {

// Calls body(std::true_type) or body(std::false_type): a sweep written once whose
// option is a compile-time constant inside, so an option that is off costs nothing in
// the inner loop (a per-pair test of every option was 12 % of the default's step).
// In such a body, a lambda inside an OpenMP loop names the enclosing function's locals
// in init-captures ([&, inverseRe = inverseRe]): clang 14-16 rejects implicit
// references to them from an OpenMP region in a generic lambda (the fuzz build).
template <class Body>
void withOption(bool on, Body&& body) {
  if (on) body(std::true_type{});
  else body(std::false_type{});
}

// withOptions(body, a, b, ...) calls body(A, B, ...), each argument std::true_type or
// std::false_type as its flag is on or off: withOption nested once per flag, without the
// nesting in the sweep.
template <class Body>
void withOptions(Body&& body) {
  body();
}

template <class Body, class... Flags>
void withOptions(Body&& body, bool first, Flags... rest) {
  withOption(first, [&](auto flag) { withOptions([&](auto... flags) { body(flag, flags...); }, rest...); });
}

}  // namespace wcmps
