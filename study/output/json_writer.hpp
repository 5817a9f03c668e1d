#pragma once
// A small streaming JSON writer for summary.json: objects, arrays, strings
// and numbers (non-finite numbers are written as null).

#include <string>
#include <vector>

namespace pneumap {

class JsonWriter {
 public:
  JsonWriter& begin_object(const char* key = nullptr);
  JsonWriter& end_object();
  JsonWriter& begin_array(const char* key);
  JsonWriter& end_array();
  JsonWriter& field(const char* key, double v);
  JsonWriter& field(const char* key, long v);
  JsonWriter& field(const char* key, int v) { return field(key, static_cast<long>(v)); }
  JsonWriter& field(const char* key, bool v);
  JsonWriter& field(const char* key, const std::string& v);
  JsonWriter& field(const char* key, const char* v) { return field(key, std::string(v)); }
  JsonWriter& null_field(const char* key);
  JsonWriter& value(const std::string& v);
  const std::string& str() const { return out_; }

 private:
  void open(const char* key);
  void indent();
  std::string out_;
  std::vector<bool> first_;  // per open container: nothing written in it yet
};

std::string json_quote(const std::string& s);

}  // namespace pneumap
