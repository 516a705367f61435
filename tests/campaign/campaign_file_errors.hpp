// What the campaign-file tests use to check a refusal: the message, its file and line.
#pragma once

#include <string>

#include <gfo/campaign/campaign_file.hpp>

namespace gfo::campaign::testing {

// The message of the CampaignFileError that parsing `text` as "bad.toml" throws ("" if none).
inline std::string error_of(const std::string& text) {
  try {
    parse_campaign(text, "bad.toml");
  } catch (const CampaignFileError& error) {
    return error.what();
  }
  return "";
}

}  // namespace gfo::campaign::testing

// `text` is refused at line `line` of bad.toml with a message containing `phrase`.
#define EXPECT_REFUSED(text, line, phrase)                                \
  do {                                                                    \
    const std::string message = ::gfo::campaign::testing::error_of(text); \
    EXPECT_EQ(message.rfind("bad.toml:" #line ": ", 0), 0u) << message;   \
    EXPECT_NE(message.find(phrase), std::string::npos) << message;        \
  } while (false)
