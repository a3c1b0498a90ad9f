// libFuzzer target: parameters.json text -> CaseParameters -> JSON must round-trip unchanged.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "flowlens/core/Error.h"
#include "flowlens/pipeline/CaseParameters.h"

namespace {

// Aborts (a finding) when the JSON written for parameters does not read back the same.
void requireSame(const nlohmann::json& expected, const nlohmann::json& actual, const char* how) {
  if (expected == actual) return;
  std::fprintf(stderr, "parameters round trip (%s) changed the JSON:\n%s\n---\n%s\n", how,
               expected.dump(1).c_str(), actual.dump(1).c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using flowlens::pipeline::parametersFromJson;
  using flowlens::pipeline::toJson;
  const nlohmann::json input = nlohmann::json::parse(data, data + size, nullptr, false);
  if (input.is_discarded()) return 0;
  nlohmann::json written;
  try {
    written = toJson(parametersFromJson(input, "fuzz"));
  } catch (const flowlens::InputError&) {
    return 0;  // rejected: expected
  }
  // What toJson gives must be accepted again (an InputError here escapes: a bug) and give the
  // same JSON, both in memory and through the text parameters.json holds.
  requireSame(written, toJson(parametersFromJson(written, "fuzz round trip")), "in memory");
  const auto reread = nlohmann::json::parse(written.dump(2), nullptr, false);
  if (reread.is_discarded()) requireSame(written, reread, "dump() is not valid JSON");
  requireSame(written, toJson(parametersFromJson(reread, "fuzz text round trip")), "as text");
  return 0;
}
