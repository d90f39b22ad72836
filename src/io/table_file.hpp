// A small HDF5 file of fixed-size columns (one value per row: numbers as float64 with "units" and
// "description" attributes, texts as variable-length UTF-8 strings) and root attributes, written whole: under a
// temporary name in the target's folder, renamed onto the path once it is closed, so a reader never sees
// half a file. The sweep's summary.h5 is one.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace floatdyn {

struct TableFile {
  struct Numbers {
    std::string path;  // "cases/wall_time"; groups created as needed
    std::vector<double> values;
    std::string units;
    std::string description;
  };
  struct Texts {
    std::string path;
    std::vector<std::string> values;
    std::string description;
  };
  std::map<std::string, std::string> text_attributes;  // on the root
  std::map<std::string, double> number_attributes;
  std::vector<Numbers> numbers;
  std::vector<Texts> texts;
};

// std::runtime_error naming the call and object when HDF5 fails (nothing is left under the path then).
void write_table_file(const std::string& path, const TableFile& table);

}  // namespace floatdyn
