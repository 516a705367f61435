#include "studio/http.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <string>

namespace gfo::studio {
namespace {

using Status = ParsedRequest::Status;

ParsedRequest refused(int status, const std::string& message) {
  ParsedRequest parsed;
  parsed.status = Status::refused;
  parsed.refusal = error_reply(status, message);
  return parsed;
}

// RFC 9110's token: the characters of a method or a header name.
bool is_token(std::string_view text) {
  if (text.empty()) return false;
  return std::all_of(text.begin(), text.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return std::isalnum(u) || std::string_view("!#$%&'*+-.^_`|~").find(c) != std::string_view::npos;
  });
}

bool has_control(std::string_view text, bool tab_allowed) {
  return std::any_of(text.begin(), text.end(), [&](char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u < 0x20 && !(tab_allowed && c == '\t')) || u == 0x7f;
  });
}

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t'))
    text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t'))
    text.remove_suffix(1);
  return text;
}

// The line starting at `begin`, without its LF or CRLF; npos for `next` when no LF has come.
struct Line {
  std::string_view text;
  std::size_t next = std::string_view::npos;  // where the following line starts
};
Line line_at(std::string_view bytes, std::size_t begin) {
  const std::size_t lf = bytes.find('\n', begin);
  if (lf == std::string_view::npos) return {bytes.substr(begin), std::string_view::npos};
  std::string_view text = bytes.substr(begin, lf - begin);
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  return {text, lf + 1};
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

const char* reason(int status) {
  switch (status) {
    case 100:
      return "Continue";
    case 200:
      return "OK";
    case 201:
      return "Created";
    case 202:
      return "Accepted";
    case 400:
      return "Bad Request";
    case 404:
      return "Not Found";
    case 405:
      return "Method Not Allowed";
    case 408:
      return "Request Timeout";
    case 409:
      return "Conflict";
    case 411:
      return "Length Required";
    case 413:
      return "Content Too Large";
    case 414:
      return "URI Too Long";
    case 431:
      return "Request Header Fields Too Large";
    case 500:
      return "Internal Server Error";
    case 501:
      return "Not Implemented";
    case 503:
      return "Service Unavailable";
    case 505:
      return "HTTP Version Not Supported";
    default:
      return "Status";
  }
}

}  // namespace

std::string quoted_prefix(std::string_view text, std::size_t limit) {
  if (text.size() <= limit) return std::string(text);
  return std::string(text.substr(0, limit)) + "...";
}

std::string percent_decode(std::string_view text, bool plus_is_space) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '%' && i + 2 < text.size()) {
      const int high = hex_digit(text[i + 1]), low = hex_digit(text[i + 2]);
      if (high >= 0 && low >= 0) {
        out += static_cast<char>(high * 16 + low);
        i += 2;
        continue;
      }
    }
    out += plus_is_space && c == '+' ? ' ' : c;
  }
  return out;
}

bool may_end_head(std::string_view bytes, std::size_t from) {
  for (std::size_t lf = bytes.find('\n', from); lf != std::string_view::npos;
       lf = bytes.find('\n', lf + 1)) {
    if (lf + 1 < bytes.size() && bytes[lf + 1] == '\n') return true;
    if (lf + 2 < bytes.size() && bytes[lf + 1] == '\r' && bytes[lf + 2] == '\n') return true;
  }
  return false;
}

std::multimap<std::string, std::string> parse_query(std::string_view target) {
  std::multimap<std::string, std::string> query;
  const auto mark = target.find('?');
  if (mark == std::string_view::npos) return query;
  std::string_view rest = target.substr(mark + 1);
  while (!rest.empty()) {
    const auto amp = rest.find('&');
    const std::string_view item = rest.substr(0, amp);
    rest = amp == std::string_view::npos ? std::string_view() : rest.substr(amp + 1);
    if (item.empty()) continue;
    const auto equals = item.find('=');
    const std::string_view key = item.substr(0, equals);
    const std::string_view value =
        equals == std::string_view::npos ? std::string_view() : item.substr(equals + 1);
    query.emplace(percent_decode(key, true), percent_decode(value, true));
  }
  return query;
}

namespace {

// The steps of parse_request. Each fills its part of `request`, or returns what parse_request
// answers instead: a refusal, or "incomplete" while more bytes are needed.
using Answer = std::optional<ParsedRequest>;

const std::string kExpectedLine = "expected METHOD TARGET HTTP/1.1, e.g. GET / HTTP/1.1";

// METHOD TARGET HTTP/1.1.
Answer read_request_line(std::string_view line, const HttpLimits& limits, HttpRequest& request) {
  const auto first_space = line.find(' ');
  const auto last_space = line.rfind(' ');
  if (first_space == std::string_view::npos || first_space == last_space)
    return refused(
        400, "the request line '" + quoted_prefix(line) + "' could not be read; " + kExpectedLine);
  const std::string_view method = line.substr(0, first_space);
  const std::string_view target = line.substr(first_space + 1, last_space - first_space - 1);
  const std::string_view version = line.substr(last_space + 1);
  if (!is_token(method))
    return refused(
        400, "the request line '" + quoted_prefix(line) + "' has no method; " + kExpectedLine);
  if (version != "HTTP/1.1" && version != "HTTP/1.0") {
    const bool looks_like_http = version.size() == 8 && version.substr(0, 5) == "HTTP/" &&
                                 std::isdigit(static_cast<unsigned char>(version[5])) &&
                                 version[6] == '.' &&
                                 std::isdigit(static_cast<unsigned char>(version[7]));
    if (looks_like_http)
      return refused(505, "HTTP version '" + std::string(version) +
                              "' is not served; expected HTTP/1.1 (or HTTP/1.0)");
    return refused(400, "the request line '" + quoted_prefix(line) +
                            "' does not end in an HTTP version; " + kExpectedLine);
  }
  if (target.size() > limits.max_target_bytes)
    return refused(414, "the request target has " + std::to_string(target.size()) +
                            " bytes; expected at most " + std::to_string(limits.max_target_bytes));
  if (target.empty() || target.front() != '/' || has_control(target, false) ||
      target.find(' ') != std::string_view::npos)
    return refused(400, "the request target '" + quoted_prefix(target) +
                            "' is not a path; expected one starting with '/', without spaces "
                            "or control characters");
  if (method != "GET" && method != "POST")
    return refused(405,
                   "method '" + quoted_prefix(method) + "' is not served; expected GET or POST");
  request.method = std::string(method);
  request.target = std::string(target);
  return std::nullopt;
}

// The headers from `at` up to the empty line that ends them; `at` is then where the body starts.
Answer read_headers(std::string_view bytes, std::size_t& at, const HttpLimits& limits, bool at_end,
                    HttpRequest& request) {
  for (;;) {
    const Line header = line_at(bytes, at);
    const std::size_t head_so_far =
        header.next == std::string_view::npos ? bytes.size() : header.next;
    if (head_so_far > limits.max_head_bytes)
      return refused(431, "the request line and headers are longer than " +
                              std::to_string(limits.max_head_bytes) + " bytes; expected fewer");
    if (header.next == std::string_view::npos) {
      if (at_end)
        return refused(400,
                       "the connection closed before the headers ended with an empty "
                       "line; expected each header on a line of its own, then an empty "
                       "line");
      return ParsedRequest{};
    }
    at = header.next;
    if (header.text.empty()) return std::nullopt;
    if (header.text.front() == ' ' || header.text.front() == '\t')
      return refused(400, "header line '" + quoted_prefix(header.text) +
                              "' continues the one before (obsolete line folding); expected "
                              "each header on one line");
    const auto colon = header.text.find(':');
    if (colon == std::string_view::npos || !is_token(header.text.substr(0, colon)))
      return refused(400, "header line '" + quoted_prefix(header.text) +
                              "' is not 'Name: value'; expected a name without spaces, a "
                              "colon and the value");
    const std::string_view value = trim(header.text.substr(colon + 1));
    if (has_control(value, true))
      return refused(400, "header '" + std::string(header.text.substr(0, colon)) +
                              "' has a control character in its value; expected printable "
                              "text");
    request.headers.emplace_back(lower(header.text.substr(0, colon)), std::string(value));
  }
}

// The body's length from Content-Length, and whether the client waits for "100 Continue".
// Chunked bodies are not taken (no client of the studio sends them), and a length that is not
// a plain count is refused, never guessed.
Answer read_body_length(const HttpRequest& request, const HttpLimits& limits,
                        std::optional<std::size_t>& length, bool& expects_continue) {
  for (const auto& [name, value] : request.headers) {
    if (name == "transfer-encoding")
      return refused(501, "Transfer-Encoding '" + quoted_prefix(value) +
                              "' is not taken; expected the body with a Content-Length header");
    if (name == "expect" && lower(value) == "100-continue") expects_continue = true;
    if (name != "content-length") continue;
    const std::string expected =
        "expected a whole number of bytes, at most " + std::to_string(limits.max_body_bytes);
    if (value.empty() ||
        !std::all_of(value.begin(), value.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return refused(
          400, "Content-Length '" + quoted_prefix(value) + "' is not a byte count; " + expected);
    const std::string_view digits =
        std::string_view(value).substr(std::min(value.find_first_not_of('0'), value.size()));
    std::size_t count = 0;
    bool too_large = digits.size() > 18;  // beyond any cap, and std::size_t arithmetic
    for (char c : digits) {
      if (too_large) break;
      count = count * 10 + static_cast<std::size_t>(c - '0');
    }
    too_large = too_large || count > limits.max_body_bytes;
    if (too_large)
      return refused(413, "Content-Length " + quoted_prefix(value) +
                              " is more than the studio takes (" +
                              std::to_string(limits.max_body_bytes) + " bytes at most)");
    if (length && *length != count)
      return refused(400, "Content-Length is given twice, as " + std::to_string(*length) + " and " +
                              std::to_string(count) + "; expected one length");
    length = count;
  }
  if (!length && request.method == "POST")
    return refused(411,
                   "a POST needs a Content-Length header; expected Content-Length: "
                   "<bytes of the JSON body>");
  return std::nullopt;
}

}  // namespace

ParsedRequest parse_request(std::string_view bytes, const HttpLimits& limits, bool at_end) {
  // Empty lines before the request line are skipped (RFC 9112, 2.2).
  std::size_t begin = 0;
  while (begin < bytes.size() && (bytes[begin] == '\r' || bytes[begin] == '\n'))
    ++begin;
  const Line request_line = line_at(bytes, begin);
  // Method, target and version with a space between: the line can be no longer than this.
  const std::size_t max_line = limits.max_target_bytes + 32;
  if (request_line.next == std::string_view::npos) {
    if (request_line.text.size() > max_line)
      return refused(414, "the request line is longer than " + std::to_string(max_line) +
                              " bytes; expected a target of at most " +
                              std::to_string(limits.max_target_bytes) + " bytes");
    if (at_end)
      return refused(400, bytes.empty()
                              ? "the connection closed before a request was sent; " + kExpectedLine
                              : "the connection closed before the request line ended "
                                "with a line break; " +
                                    kExpectedLine);
    return {};
  }

  HttpRequest request;
  if (Answer answer = read_request_line(request_line.text, limits, request)) return *answer;
  std::size_t head_end = request_line.next;
  if (Answer answer = read_headers(bytes, head_end, limits, at_end, request)) return *answer;
  std::optional<std::size_t> length;
  bool expects_continue = false;
  if (Answer answer = read_body_length(request, limits, length, expects_continue)) return *answer;

  const std::size_t body_bytes = length.value_or(0);
  if (bytes.size() - head_end < body_bytes) {
    if (at_end)
      return refused(400, "the connection closed after " + std::to_string(bytes.size() - head_end) +
                              " bytes of the body; expected Content-Length " +
                              std::to_string(body_bytes));
    ParsedRequest waiting;
    waiting.expects_continue = expects_continue;
    waiting.needed = head_end + body_bytes;
    return waiting;
  }
  request.body = std::string(bytes.substr(head_end, body_bytes));

  const std::string_view target = request.target;
  const std::string_view raw_path = target.substr(0, target.find('?'));
  request.path = percent_decode(raw_path, false);
  if (has_control(request.path, false))
    return refused(400, "the path '" + quoted_prefix(raw_path) +
                            "' decodes to a control character; expected printable characters");
  request.query = parse_query(target);

  ParsedRequest parsed;
  parsed.status = Status::complete;
  parsed.request = std::move(request);
  return parsed;
}

std::string serialize_reply(const Reply& reply) {
  std::string head = "HTTP/1.1 " + std::to_string(reply.status) + " " + reason(reply.status) +
                     "\r\nContent-Type: " + reply.content_type +
                     "\r\nContent-Length: " + std::to_string(reply.body.size()) +
                     "\r\nCache-Control: " + reply.cache_control +
                     "\r\nX-Content-Type-Options: nosniff\r\nConnection: close\r\n";
  if (reply.status == 405) head += "Allow: GET, POST\r\n";
  if (!reply.filename.empty())
    head += "Content-Disposition: attachment; filename=\"" + reply.filename + "\"\r\n";
  return head + "\r\n" + reply.body;
}

}  // namespace gfo::studio
