#include "src/io/table_file.hpp"

#include <unistd.h>

#include <filesystem>

#include "src/io/hdf5_file.hpp"

namespace floatdyn {

namespace {

void write_numbers(const hdf5::File& file, const TableFile::Numbers& column) {
  const hdf5::Dataspace space = hdf5::Dataspace::simple({column.values.size()});
  hdf5::Dataset d = hdf5::Dataset::create(file, column.path, H5T_IEEE_F64LE, space);
  if (!column.values.empty()) d.write(H5T_NATIVE_DOUBLE, column.values.data());
  hdf5::write_attribute(d, "units", column.units);
  hdf5::write_attribute(d, "description", column.description);
}

void write_texts(const hdf5::File& file, const TableFile::Texts& column) {
  const hdf5::Datatype type = hdf5::Datatype::variable_string();
  const hdf5::Dataspace space = hdf5::Dataspace::simple({column.values.size()});
  hdf5::Dataset d = hdf5::Dataset::create(file, column.path, type.id(), space);
  std::vector<const char*> pointers;
  for (const std::string& v : column.values) pointers.push_back(v.c_str());
  if (!pointers.empty()) d.write(type.id(), pointers.data());
  hdf5::write_attribute(d, "description", column.description);
}

}  // namespace

void write_table_file(const std::string& path, const TableFile& table) {
  const std::filesystem::path target(path);
  const std::filesystem::path temporary =
      target.parent_path() / ("." + target.filename().string() + ".partial-" + std::to_string(getpid()));
  try {
    {
      const hdf5::PropertyList access(H5P_FILE_ACCESS);
      hdf5::File file = hdf5::File::create(temporary.string(), access, path);
      for (const auto& [name, value] : table.text_attributes) hdf5::write_attribute(file, name, value);
      for (const auto& [name, value] : table.number_attributes) hdf5::write_attribute(file, name, value);
      for (const TableFile::Numbers& c : table.numbers) write_numbers(file, c);
      for (const TableFile::Texts& c : table.texts) write_texts(file, c);
      file.close();
    }
    std::filesystem::rename(temporary, target);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
}

}  // namespace floatdyn
