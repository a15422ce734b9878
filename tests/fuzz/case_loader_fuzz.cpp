// libFuzzer target for the case loader: any byte string must either load or be
// refused with a CaseError (exit code 2 in the driver); nothing else may escape,
// crash or trip the sanitizers. Built by scripts/fuzz (clang), not by scripts/test.
#include "wcmps/case/case_loader.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const wcmps::CaseConfig c = wcmps::loadCaseText(text, "fuzz.toml");
    (void)c;
  } catch (const wcmps::CaseError&) {
    // refused with a message: the expected outcome for most inputs
  }
  return 0;
}
