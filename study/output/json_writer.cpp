#include "study/output/json_writer.hpp"

#include <cmath>
#include <fmt/format.h>

namespace pneumap {

std::string json_quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    switch (c) {
      case '"': q += "\\\""; break;
      case '\\': q += "\\\\"; break;
      case '\n': q += "\\n"; break;
      case '\t': q += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) q += fmt::format("\\u{:04x}", static_cast<int>(c));
        else q += c;
    }
  }
  return q + "\"";
}

void JsonWriter::indent() { out_.append(2 * first_.size(), ' '); }

void JsonWriter::open(const char* key) {
  if (!first_.empty()) {
    if (!first_.back()) out_ += ",";
    out_ += "\n";
    first_.back() = false;
    indent();
  }
  if (key) out_ += json_quote(key) + ": ";
}

JsonWriter& JsonWriter::begin_object(const char* key) {
  open(key);
  out_ += "{";
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::end_object() {
  first_.pop_back();
  out_ += "\n";
  indent();
  out_ += "}";
  if (first_.empty()) out_ += "\n";
  return *this;
}
JsonWriter& JsonWriter::begin_array(const char* key) {
  open(key);
  out_ += "[";
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::end_array() {
  first_.pop_back();
  out_ += "\n";
  indent();
  out_ += "]";
  return *this;
}
JsonWriter& JsonWriter::field(const char* key, double v) {
  open(key);
  out_ += std::isfinite(v) ? fmt::format("{:.9g}", v) : "null";
  return *this;
}
JsonWriter& JsonWriter::field(const char* key, long v) {
  open(key);
  out_ += fmt::format("{}", v);
  return *this;
}
JsonWriter& JsonWriter::field(const char* key, bool v) {
  open(key);
  out_ += v ? "true" : "false";
  return *this;
}
JsonWriter& JsonWriter::field(const char* key, const std::string& v) {
  open(key);
  out_ += json_quote(v);
  return *this;
}
JsonWriter& JsonWriter::null_field(const char* key) {
  open(key);
  out_ += "null";
  return *this;
}
JsonWriter& JsonWriter::value(const std::string& v) {
  open(nullptr);
  out_ += json_quote(v);
  return *this;
}

}  // namespace pneumap
