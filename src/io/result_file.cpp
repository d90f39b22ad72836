#include "src/io/result_file.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace floatdyn {

namespace {

// Chunks of at least this many rows, and at least one flush's worth.
constexpr hsize_t minimum_chunk_rows = 256;

int checked_flush_every(int flush_every) {
  if (flush_every < 1) throw std::invalid_argument("ResultFile: flush_every must be at least 1");
  return flush_every;
}

hdf5::PropertyList latest_format(const std::string& path) {
  hdf5::PropertyList access(H5P_FILE_ACCESS);
  hdf5::check(H5Pset_libver_bounds(access.id(), H5F_LIBVER_LATEST, H5F_LIBVER_LATEST),
              "H5Pset_libver_bounds", path);
  return access;
}

// Shape (rows) for width 1, (rows, width) otherwise.
std::vector<hsize_t> shape(hsize_t rows, int width) {
  if (width == 1) return {rows};
  return {rows, static_cast<hsize_t>(width)};
}

// "solver/wall_time[s]" -> {"solver/wall_time", "s"}; no brackets -> no units.
std::pair<std::string, std::string> name_and_units(const std::string& key) {
  const std::size_t open = key.rfind('[');
  if (open == std::string::npos || key.back() != ']') return {key, ""};
  return {key.substr(0, open), key.substr(open + 1, key.size() - open - 2)};
}

void write_number(const hdf5::File& file, const std::string& key, double value) {
  const auto [name, units] = name_and_units(key);
  hdf5::Dataset dataset = hdf5::Dataset::create(file, name, H5T_IEEE_F64LE, hdf5::Dataspace::scalar());
  dataset.write(H5T_NATIVE_DOUBLE, &value);
  if (!units.empty()) hdf5::write_attribute(dataset, "units", units);
}

void write_text(const hdf5::File& file, const std::string& key, const std::string& value) {
  const std::size_t slash = key.rfind('/');
  if (slash == std::string::npos) {
    hdf5::write_attribute(file, key, value);
    return;
  }
  const std::string owner = key.substr(0, slash);
  if (!hdf5::exists(file, owner)) hdf5::Group::create(file, owner);
  hdf5::write_attribute(hdf5::Object::open(file, owner), key.substr(slash + 1), value);
}

// A symbolic link is followed, so the new file replaces the one it points to, as writing through it would.
std::string final_location(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_symlink(path, error)) return path;
  const std::filesystem::path target = std::filesystem::weakly_canonical(path, error);
  return error ? path : target.string();
}

// A name of this process's own in the target's folder (a rename within one file system is atomic).
std::string temporary_location(const std::string& target) {
  const std::filesystem::path p(target);
  return (p.parent_path() / ("." + p.filename().string() + ".partial-" + std::to_string(::getpid()))).string();
}

}  // namespace

ResultFile::ResultFile(const std::string& path, int flush_every)
    : path_(path),
      target_(final_location(path)),
      temporary_(temporary_location(target_)),
      flush_every_(checked_flush_every(flush_every)),
      file_(hdf5::File::create(temporary_, latest_format(path), path)) {
  try {
    hdf5::write_attribute(file_, "status", "running");
  } catch (...) {
    discard();
    throw;
  }
}

ResultFile::~ResultFile() {
  if (done_) return;
  if (stage_ == Stage::declaring) {
    discard();
    return;
  }
  try {
    fail("result file closed before the end of the run");
  } catch (...) {  // a destructor must not throw; the status stays "running"
  }
}

void ResultFile::require(Stage stage, const char* call) const {
  if (stage_ == stage) return;
  const char* reason = stage_ == Stage::declaring ? "start() was not called"
                       : stage_ == Stage::writing ? "start() was already called"
                                                  : "the file is closed";
  throw std::logic_error(std::string("ResultFile::") + call + ": " + reason + " (" + path_ + ")");
}

void ResultFile::set_root_attribute(const std::string& name, const std::string& value) {
  require(Stage::declaring, "set_root_attribute");
  hdf5::write_attribute(file_, name, value);
}

void ResultFile::set_root_attribute(const std::string& name, double value) {
  require(Stage::declaring, "set_root_attribute");
  hdf5::write_attribute(file_, name, value);
}

namespace {

hdf5::Object object_at(const hdf5::File& file, const std::string& path) {
  if (!hdf5::exists(file, path)) hdf5::Group::create(file, path);
  return hdf5::Object::open(file, path);
}

}  // namespace

void ResultFile::set_attribute(const std::string& object_path, const std::string& name, double value) {
  require(Stage::declaring, "set_attribute");
  hdf5::write_attribute(object_at(file_, object_path), name, value);
}

void ResultFile::set_attribute(const std::string& object_path, const std::string& name, const std::string& value) {
  require(Stage::declaring, "set_attribute");
  hdf5::write_attribute(object_at(file_, object_path), name, value);
}

int ResultFile::declare(const Column& column) {
  require(Stage::declaring, "declare");
  if (column.width < 1) throw std::invalid_argument("ResultFile::declare: width < 1 for " + column.path);
  const hsize_t chunk_rows = std::max(minimum_chunk_rows, static_cast<hsize_t>(flush_every_));
  std::vector<hsize_t> max_dims = shape(0, column.width);
  max_dims[0] = H5S_UNLIMITED;
  const std::vector<hsize_t> chunk = shape(chunk_rows, column.width);
  const hdf5::PropertyList create(H5P_DATASET_CREATE);
  hdf5::check(H5Pset_chunk(create.id(), static_cast<int>(chunk.size()), chunk.data()), "H5Pset_chunk",
              path_ + ":" + column.path);
  hdf5::Dataset dataset =
      hdf5::Dataset::create(file_, column.path, H5T_IEEE_F64LE,
                            hdf5::Dataspace::simple(shape(0, column.width), max_dims), create.id());
  hdf5::write_attribute(dataset, "units", column.units);
  hdf5::write_attribute(dataset, "description", column.description);
  series_.push_back(Series{std::move(dataset), column.width,
                           std::vector<double>(static_cast<std::size_t>(column.width)), false, {}});
  return static_cast<int>(series_.size()) - 1;
}

void ResultFile::start() {
  require(Stage::declaring, "start");
  file_.start_swmr_write();
  std::error_code error;
  std::filesystem::rename(temporary_, target_, error);
  if (error) {
    discard();
    throw std::runtime_error("cannot rename " + temporary_ + " onto " + path_ + ": " + error.message());
  }
  stage_ = Stage::writing;
}

void ResultFile::discard() {
  series_.clear();
  file_ = hdf5::File();
  std::error_code error;
  std::filesystem::remove(temporary_, error);
  stage_ = Stage::closed;
  done_ = true;
}

void ResultFile::append(int id, const double* row) {
  require(Stage::writing, "append");
  if (id < 0 || id >= static_cast<int>(series_.size()))
    throw std::out_of_range("ResultFile::append: no dataset with id " + std::to_string(id));
  Series& series = series_[static_cast<std::size_t>(id)];
  if (series.row_given)
    throw std::logic_error("ResultFile::append: two rows for " + series.dataset.object() +
                           " before end_row()");
  std::copy(row, row + series.width, series.row.begin());
  series.row_given = true;
}

void ResultFile::end_row() {
  require(Stage::writing, "end_row");
  for (const Series& series : series_)
    if (!series.row_given)
      throw std::logic_error("ResultFile::end_row: no row for " + series.dataset.object());
  for (Series& series : series_) {
    series.pending.insert(series.pending.end(), series.row.begin(), series.row.end());
    series.row_given = false;
  }
  ++rows_;
  if (rows_ - written_rows_ >= flush_every_) flush();
}

void ResultFile::write_pending() {
  if (rows_ == written_rows_) return;
  const auto first = static_cast<hsize_t>(written_rows_);
  const auto count = static_cast<hsize_t>(rows_ - written_rows_);
  for (Series& series : series_) {
    series.dataset.set_extent(shape(first + count, series.width));
    hdf5::Dataspace selection = hdf5::Dataspace::of(series.dataset);
    std::vector<hsize_t> start = shape(first, series.width);
    if (series.width > 1) start[1] = 0;
    selection.select(start, shape(count, series.width));
    series.dataset.write(H5T_NATIVE_DOUBLE, hdf5::Dataspace::simple(shape(count, series.width)),
                         selection, series.pending.data());
    series.pending.clear();
  }
  written_rows_ = rows_;
}

void ResultFile::flush() {
  if (stage_ == Stage::closed)
    throw std::logic_error("ResultFile::flush: the file is closed (" + path_ + ")");
  write_pending();
  file_.flush();
}

void ResultFile::close_writer() {
  if (stage_ == Stage::closed) return;
  stage_ = Stage::closed;
  try {
    write_pending();
  } catch (...) {
    series_.clear();
    file_ = hdf5::File();
    throw;
  }
  series_.clear();
  file_.close();
}

hdf5::File ResultFile::reopen() const {
  return hdf5::File::open(target_, H5F_ACC_RDWR, latest_format(path_).id());
}

void ResultFile::finish(const std::map<std::string, double>& numbers,
                        const std::map<std::string, std::string>& texts, const std::string& status) {
  if (done_) throw std::logic_error("ResultFile::finish: the run already ended (" + path_ + ")");
  if (stage_ == Stage::declaring) start();  // a run of no rows is still a complete file
  close_writer();
  hdf5::File file = reopen();
  for (const auto& [key, value] : numbers) write_number(file, key, value);
  for (const auto& [key, value] : texts) write_text(file, key, value);
  hdf5::write_attribute(file, "status", status);
  file.close();
  done_ = true;
}

void ResultFile::fail(const std::string& reason) {
  if (done_) return;
  if (stage_ == Stage::declaring) {
    discard();
    return;
  }
  try {
    close_writer();
  } catch (const std::exception&) {  // rows since the last flush are lost; the failure is still recorded
  }
  hdf5::File file = reopen();
  hdf5::write_attribute(file, "status", "failed: " + reason);
  file.close();
  done_ = true;
}

}  // namespace floatdyn
