// A minimal JSON writer for the --json outputs (numbers with full precision, escaped strings).
#pragma once

#include <string>
#include <vector>

namespace floatdyn::cli {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(const std::string& k);
  JsonWriter& number(double x);
  JsonWriter& string(const std::string& s);
  JsonWriter& array(const std::vector<double>& values);
  const std::string& str() const { return out_; }

 private:
  void separator();
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

}  // namespace floatdyn::cli
