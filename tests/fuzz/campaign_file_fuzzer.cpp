// libFuzzer target: the campaign-file reader. Any text must give a campaign or a
// std::exception with a message; a crash, a sanitizer report or another exception is a bug. A
// campaign that was accepted must write back to a file that reads back to the same campaign
// (otherwise abort: a finding). Both reads name the same source, which the file's header
// comment repeats.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include <gfo/campaign/campaign_file.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  gfo::campaign::CampaignSpec spec;
  try {
    spec = gfo::campaign::parse_campaign(text, "fuzz");
  } catch (const std::exception&) {
    return 0;  // refused with a message: the reader's job
  }
  const std::string written = gfo::campaign::to_toml(spec);
  try {
    const std::string again =
        gfo::campaign::to_toml(gfo::campaign::parse_campaign(written, "fuzz"));
    if (again != written) {
      std::fprintf(stderr, "written back differently:\n%s\n---\n%s\n", written.c_str(),
                   again.c_str());
      std::abort();
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "an accepted campaign written back is refused: %s\n%s\n", error.what(),
                 written.c_str());
    std::abort();
  }
  return 0;
}
