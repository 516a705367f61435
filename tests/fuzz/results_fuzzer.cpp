// libFuzzer target: the results.json reader. Any bytes must give a result set or a
// std::exception with a message; a crash, a sanitizer report or another exception is a bug. A
// result set that was accepted must write back to JSON that reads back to the same set
// (otherwise abort: a finding).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include <nlohmann/json.hpp>

#include <gfo/campaign/results.hpp>
#include <gfo/common/json_parse.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // As load_results reads a file: through parse_json, which bounds the nesting depth.
  nlohmann::json json;
  try {
    json = gfo::parse_json({reinterpret_cast<const char*>(data), size});
  } catch (const gfo::JsonParseError&) {
    return 0;
  }
  gfo::campaign::ResultSet results;
  try {
    results = gfo::campaign::result_set_from_json(json, "fuzz");
  } catch (const std::exception&) {
    return 0;  // refused with a message: the reader's job
  }
  const nlohmann::json written = gfo::campaign::to_json(results);
  try {
    const nlohmann::json again =
        gfo::campaign::to_json(gfo::campaign::result_set_from_json(written, "fuzz (written back)"));
    if (again != written) {
      std::fprintf(stderr, "written back differently:\n%s\n---\n%s\n", written.dump().c_str(),
                   again.dump().c_str());
      std::abort();
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "an accepted result set written back is refused: %s\n%s\n", error.what(),
                 written.dump().c_str());
    std::abort();
  }
  return 0;
}
