// Reading a campaign file's TOML values, each refused with "FILE:LINE: what is wrong; what was
// expected" (CampaignFileError), and its tables against the keys each knows.
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <gfo/common/settings.hpp>

namespace gfo::campaign {

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const toml::source_region& where, const std::string& what) const;
  [[noreturn]] void fail(const toml::node& node, const std::string& what) const;
  // For what the file lacks: line 1.
  [[noreturn]] void fail_at_start(const std::string& what) const;
  [[noreturn]] void wrong_type(const toml::node& node, const std::string& key,
                               const std::string& expected) const;

  std::int64_t integer(const toml::node& node, const std::string& key,
                       const WholeSetting& setting) const;
  // A finite number, integer or not; -0.0 reads as +0.
  double number(const toml::node& node, const std::string& key, const std::string& expected) const;
  std::string string(const toml::node& node, const std::string& key) const;
  // A string that names something (the campaign, a solver, a problem): no control character.
  std::string name(const toml::node& node, const std::string& key) const;
  const toml::array& nonempty_array(const toml::node& node, const std::string& key,
                                    const std::string& expected) const;
  // Option values become the text gfo::ParameterReader parses.
  std::string option_text(const toml::node& node, const std::string& key) const;

  // Text quoted in a message: control characters escaped, at most 60 characters.
  static std::string printable(std::string_view text);
  // A value quoted in a message, at most 60 characters.
  static std::string describe(const toml::node& node);

 private:
  std::string source_;
};

// A key a table of a campaign file knows, and what its value must be.
struct KnownKey {
  std::string name;
  std::string expected;
};

// One table of a campaign file (the top level, [suite]) and the keys it knows: the unknown ones
// are refused with the closest known ones, and a key's value is read as its entry expects.
class Section {
 public:
  // `prefix` names the table in messages on its keys: "" at the top level, "suite." for [suite].
  Section(const Reader& reader, const toml::table& table, const std::vector<KnownKey>& keys,
          std::string prefix);

  // Refuses the first key that is not among the known ones.
  void refuse_unknown_keys() const;
  // The value of a known key, or nullptr when the table lacks it.
  const toml::node* get(std::string_view key) const;
  // What a known key's value must be.
  const std::string& expected(std::string_view key) const;

  const Reader& reader() const { return reader_; }
  const toml::table& table() const { return table_; }

 private:
  const KnownKey& known(std::string_view key) const;

  const Reader& reader_;
  const toml::table& table_;
  const std::vector<KnownKey>& keys_;
  std::string prefix_;
};

}  // namespace gfo::campaign
