// The HDF5 file a run writes its results into while it runs, readable after a crash.
//
// The caller decides the layout: it declares extendible datasets of doubles (1-D, or rows x width;
// chunked; attributes "units" and "description"), calls start(), then per output row appends one row
// to every dataset and calls end_row(). Rows are buffered and written every flush_every rows and at
// close.
//
// The file uses the latest HDF5 format in SWMR write mode (H5Fstart_swmr_write in start()), so a process
// killed at any moment after start() leaves a file that holds every row up to the last flush. Its
// superblock then still says "open for writing": it opens in SWMR-read mode (H5F_ACC_SWMR_READ, h5py's
// swmr=True, floatdyn::read_dataset), while HDF5 1.10's h5dump and h5ls need `h5clear -s <file>` first.
//
// Root attribute "status" is "running" until finish() ("complete", or the status given, such as
// "interrupted at t = 12.5 s") or fail() ("failed: <reason>"); both close the SWMR file, reopen it
// read-write and write the end-of-run data, since objects other than the declared datasets cannot change in
// SWMR mode.
//
// Until start() the file lives under a temporary name in the target's folder (".<name>.partial-<pid>");
// start() renames it onto the path (through a symbolic link to the file it points to). A file that never
// started (an error while declaring, fail() or destruction before start()) is removed, so an existing file
// of that name is left as it was.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "src/io/hdf5_file.hpp"

namespace floatdyn {

class ResultFile {
 public:
  struct Column {
    std::string path;  // "states/q"; missing groups are created
    int width = 1;     // values per row: 1 -> shape (rows), k -> shape (rows, k)
    std::string units;
    std::string description;
  };

  // Creates the file under its temporary name; root attribute status = "running".
  explicit ResultFile(const std::string& path, int flush_every = 64);
  // Without finish() or fail(): fail("result file closed before the end of the run"), errors ignored.
  ~ResultFile();
  ResultFile(const ResultFile&) = delete;
  ResultFile& operator=(const ResultFile&) = delete;

  // Before start(); replaces an attribute of the same name.
  void set_root_attribute(const std::string& name, const std::string& value);
  void set_root_attribute(const std::string& name, double value);
  // Before start(); a scalar attribute on the group or dataset at object_path, a group created if missing.
  void set_attribute(const std::string& object_path, const std::string& name, double value);
  void set_attribute(const std::string& object_path, const std::string& name, const std::string& value);
  // Before start(); returns the id for append().
  int declare(const Column& column);
  void start();  // SWMR writing from here on; the file is renamed onto its path

  // One row of `width` values for dataset id; exactly one per dataset between end_row() calls.
  void append(int id, const double* row);
  void end_row();  // writes and flushes every flush_every rows
  void flush();

  // End of run. numbers: "solver/steps" -> scalar dataset; "solver/wall_time[s]" -> scalar dataset
  // solver/wall_time with attribute units = "s". texts: "name" -> root attribute; "solver/method" ->
  // attribute "method" of object solver (a group is created if missing). Then root attribute status = status.
  void finish(const std::map<std::string, double>& numbers,
              const std::map<std::string, std::string>& texts, const std::string& status = "complete");
  // A run that failed midway: every row appended so far is kept, status = "failed: <reason>".
  // Also allowed after a finish() that threw. Before start(): the temporary file is removed.
  void fail(const std::string& reason);

  long rows() const { return rows_; }  // rows ended so far, flushed or not
  const std::string& path() const { return path_; }

 private:
  struct Series {
    hdf5::Dataset dataset;
    int width;
    std::vector<double> row;      // the row being filled
    bool row_given;
    std::vector<double> pending;  // ended rows not yet written
  };
  enum class Stage { declaring, writing, closed };

  void require(Stage stage, const char* call) const;
  void write_pending();
  void close_writer();  // writes pending rows and closes; everything is closed even if that throws
  hdf5::File reopen() const;
  void discard();  // before start(): closes and removes the temporary file

  std::string path_;       // as given, for messages
  std::string target_;     // where the file ends up: path_, or the file a symbolic link path_ points to
  std::string temporary_;  // where it is written until start()
  int flush_every_;
  hdf5::File file_;
  std::vector<Series> series_;
  Stage stage_ = Stage::declaring;
  bool done_ = false;  // finish() or fail() succeeded, or the unstarted file was discarded
  long rows_ = 0;
  long written_rows_ = 0;
};

}  // namespace floatdyn
