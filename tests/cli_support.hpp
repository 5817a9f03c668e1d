#pragma once
// What the command-line tests share: running `pneumap` in a test's own
// folder, reading its outputs, and a strict little JSON reader.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <csignal>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include <fmt/format.h>

#include "db/database.hpp"
#include "temp_folder.hpp"

namespace pneumap::test {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------
// Helpers

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

inline bool contains(std::string_view text, std::string_view part) { return text.find(part) != std::string_view::npos; }

// How many times `part` occurs in `text`, not overlapping.
inline std::size_t count_of(std::string_view text, std::string_view part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string_view::npos; at = text.find(part, at + part.size())) ++n;
  return n;
}

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Result {
  int code = -1;
  std::string out, err;
};

// A test's own folder (tests/temp_folder.hpp) that can run pneumap in it.
class TempDir : public pneumap::test::TempFolder {
 public:
  // Runs `pneumap ARGS` with this folder as working directory.
  Result run(const std::string& args) const {
    const fs::path out = path() / "stdout.txt", err = path() / "stderr.txt";
    const std::string cmd = fmt::format("cd {} && {} {} >{} 2>{} </dev/null", shell_quote(path().string()),
                                        shell_quote(PNEUMAP_BINARY), args, shell_quote(out.string()),
                                        shell_quote(err.string()));
    const int status = std::system(cmd.c_str());
    Result r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    r.out = read_text(out);
    r.err = read_text(err);
    fs::remove(out);
    fs::remove(err);
    return r;
  }
};

// Whether one line of `err` names the file, the line (FILE:LINE or "line
// LINE") and, when given, the dotted key.
inline bool names(const std::string& err, const std::string& file, int line, const std::string& key) {
  const std::string at = fmt::format("{}:{}", file, line), line_word = fmt::format("line {}", line);
  const auto followed_by_digit = [](const std::string& l, std::size_t end) {
    return end < l.size() && std::isdigit(static_cast<unsigned char>(l[end]));
  };
  for (const std::string& l : lines_of(err)) {
    if (!contains(l, file) || (!key.empty() && !contains(l, key))) continue;
    for (const std::string& where : {at, line_word})
      for (std::size_t p = l.find(where); p != std::string::npos; p = l.find(where, p + 1))
        if (!followed_by_digit(l, p + where.size())) return true;
  }
  return false;
}

// --- a strict little JSON reader, enough for summary.json ---------------------

struct Json {
  enum class Kind { null, boolean, number, string, array, object };
  Kind kind = Kind::null;
  bool boolean = false;
  double number = 0;
  std::string string;
  std::vector<Json> items;
  std::vector<std::pair<std::string, Json>> members;

  const Json* get(std::string_view key) const {
    for (const auto& [k, v] : members)
      if (k == key) return &v;
    return nullptr;
  }
  bool has_string(std::string_view s) const {
    return std::any_of(items.begin(), items.end(),
                       [&](const Json& j) { return j.kind == Kind::string && j.string == s; });
  }
};

class JsonParser {
 public:
  explicit JsonParser(std::string_view text) : s_(text) {}
  Json parse() {
    Json v = value();
    ws();
    if (i_ != s_.size()) fail("text after the value");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(fmt::format("invalid JSON: {} at offset {}", what, i_));
  }
  void ws() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == '\t')) ++i_;
  }
  bool eat(char c) {
    ws();
    if (i_ < s_.size() && s_[i_] == c) return ++i_, true;
    return false;
  }
  void expect(char c) {
    if (!eat(c)) fail(fmt::format("expected '{}'", c));
  }
  bool word(std::string_view w) {
    if (s_.substr(i_, w.size()) != w) return false;
    i_ += w.size();
    return true;
  }
  std::string text() {
    if (i_ >= s_.size() || s_[i_] != '"') fail("expected a string");
    std::string out;
    for (++i_;;) {
      if (i_ >= s_.size()) fail("unterminated string");
      const char c = s_[i_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i_ >= s_.size()) fail("unterminated escape");
      const char e = s_[i_++];
      switch (e) {
        case '"': case '\\': case '/': out += e; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u':
          for (int k = 0; k < 4; ++k)
            if (i_ >= s_.size() || !std::isxdigit(static_cast<unsigned char>(s_[i_++]))) fail("bad \\u escape");
          out += '?';
          break;
        default: fail("bad escape");
      }
    }
  }
  Json value() {
    ws();
    Json v;
    if (i_ >= s_.size()) fail("unexpected end");
    if (eat('{')) {
      v.kind = Json::Kind::object;
      if (eat('}')) return v;
      do {
        ws();
        std::string key = text();
        expect(':');
        v.members.emplace_back(std::move(key), value());
      } while (eat(','));
      expect('}');
    } else if (eat('[')) {
      v.kind = Json::Kind::array;
      if (eat(']')) return v;
      do v.items.push_back(value());
      while (eat(','));
      expect(']');
    } else if (s_[i_] == '"') {
      v.kind = Json::Kind::string;
      v.string = text();
    } else if (word("true") || word("false")) {
      v.kind = Json::Kind::boolean;
      v.boolean = s_[i_ - 1] == 'e' && s_[i_ - 2] == 'u';
    } else if (word("null")) {
      v.kind = Json::Kind::null;
    } else {
      static const std::regex number(R"(-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][-+]?[0-9]+)?)");
      std::match_results<std::string_view::const_iterator> m;
      if (!std::regex_search(s_.begin() + static_cast<std::ptrdiff_t>(i_), s_.end(), m, number,
                             std::regex_constants::match_continuous))
        fail("expected a value");
      v.kind = Json::Kind::number;
      v.number = std::stod(m.str());
      i_ += static_cast<std::size_t>(m.length());
    }
    return v;
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

inline Json read_json(const fs::path& p) { return JsonParser(read_text(p)).parse(); }

// The number of a key that must hold one (0 and a test failure otherwise).
inline double number_of(const Json& obj, std::string_view key) {
  const Json* v = obj.get(key);
  if (!v || v->kind != Json::Kind::number) {
    ADD_FAILURE() << "summary.json: \"" << key << "\" is missing or not a number";
    return 0;
  }
  return v->number;
}

// ---------------------------------------------------------------------------
// Runs in the background

// A sweep started in the background by the shell is not this process's
// child, so waitpid cannot wait for it: poll (up to 10 s) until it is gone.
inline void wait_until_gone(int pid) {
  for (int k = 0; k < 1000 && ::kill(pid, 0) == 0; ++k) ::usleep(10000);
}

// Starts `pneumap ARGS` in the background in `dir` (output to `log`);
// returns its pid, 0 if it could not be started.
inline int start_in_background(const TempDir& dir, const std::string& args, const std::string& log) {
  const std::string cmd = fmt::format("cd {} && exec {} {} >{} 2>&1 </dev/null & echo $!", shell_quote(dir.path().string()),
                                      shell_quote(PNEUMAP_BINARY), args, shell_quote(log));
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return 0;
  int pid = 0;
  if (std::fscanf(p, "%d", &pid) != 1) pid = 0;
  ::pclose(p);
  return pid;
}

// Polls the database until at least `want` runs have `status` (or about
// `seconds` pass); returns the last count seen.
inline int wait_for_runs(const std::string& db_path, const std::string& status, int want, double seconds) {
  int seen = 0;
  for (int k = 0; k < seconds / 0.025 && seen < want; ++k) {
    ::usleep(25000);
    if (!fs::exists(db_path)) continue;
    try {
      pneumap::Database db(db_path, pneumap::Database::Mode::read_only);
      seen = std::stoi(*db.query("SELECT COUNT(*) FROM runs WHERE status = '" + status + "'").rows.at(0).at(0));
    } catch (const std::exception&) {
    }
  }
  return seen;
}

}  // namespace pneumap::test
