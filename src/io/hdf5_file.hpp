// Thin RAII over the HDF5 C API: handles that close themselves, and every failed call turned into a
// std::runtime_error "H5Dcreate2 failed for out.h5:/states/q: <HDF5's innermost reason>".
// HDF5's own printing of its error stack is switched off when a file is created or opened.
#pragma once

#include <string>
#include <vector>

#include <hdf5.h>

namespace floatdyn::hdf5 {

// Switches off HDF5's automatic printing of its error stack for this thread.
void silence_errors();

[[noreturn]] void throw_error(const char* call, const std::string& object);

// value, or std::runtime_error naming the call and the object if value < 0 (hid_t, herr_t, htri_t).
template <typename Result>
Result check(Result value, const char* call, const std::string& object) {
  if (value < 0) throw_error(call, object);
  return value;
}

// An open HDF5 identifier and the function that closes it. Move-only.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  // Takes ownership of id (checked: a negative id throws, naming call and object).
  Handle(hid_t id, Closer closer, const char* call, std::string file, std::string object);
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle();  // closes, ignoring failure

  hid_t id() const { return id_; }
  bool is_open() const { return id_ >= 0; }
  const std::string& file() const { return file_; }
  const std::string& object() const { return object_; }  // "/states/q"; "/" for a file
  std::string name() const { return file_.empty() ? object_ : file_ + ":" + object_; }
  // The object path of `path` below this one ("/a" + "b" -> "/a/b"; absolute paths unchanged).
  std::string below(const std::string& path) const;
  void close();  // closes now; throws on failure

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
  std::string file_;
  std::string object_;
};

class PropertyList : public Handle {
 public:
  explicit PropertyList(hid_t list_class);  // H5P_FILE_ACCESS, H5P_DATASET_CREATE, ...
};

class Datatype : public Handle {
 public:
  using Handle::Handle;
  static Datatype variable_string();  // UTF-8, variable length
};

class Dataspace : public Handle {
 public:
  using Handle::Handle;
  static Dataspace scalar();
  // max_dims empty: fixed size; H5S_UNLIMITED entries make the dimension extendible.
  static Dataspace simple(const std::vector<hsize_t>& dims, const std::vector<hsize_t>& max_dims = {});
  static Dataspace of(const Handle& dataset);
  std::vector<hsize_t> dims() const;
  void select(const std::vector<hsize_t>& start, const std::vector<hsize_t>& count);
};

class File : public Handle {
 public:
  using Handle::Handle;
  // Truncates. Errors and names() say `name` (default: path), e.g. the final name of a file written under a
  // temporary one.
  static File create(const std::string& path, const PropertyList& access, const std::string& name = "");
  static File open(const std::string& path, unsigned flags, hid_t access = H5P_DEFAULT);
  void flush();
  void start_swmr_write();
};

class Group : public Handle {
 public:
  using Handle::Handle;
  static Group create(const Handle& parent, const std::string& path);  // with missing parents
  static Group open(const Handle& parent, const std::string& path);
};

// Any object (group or dataset) opened by path, to hang attributes on.
class Object : public Handle {
 public:
  using Handle::Handle;
  static Object open(const Handle& parent, const std::string& path);
};

class Dataset : public Handle {
 public:
  using Handle::Handle;
  // Creates missing parent groups. file_type e.g. H5T_IEEE_F64LE.
  static Dataset create(const Handle& parent, const std::string& path, hid_t file_type,
                        const Dataspace& space, hid_t create_list = H5P_DEFAULT);
  static Dataset open(const Handle& parent, const std::string& path);
  void set_extent(const std::vector<hsize_t>& dims);
  void write(hid_t memory_type, const Dataspace& memory, const Dataspace& selection, const void* data);
  void write(hid_t memory_type, const void* data);  // the whole dataset
  void read(hid_t memory_type, void* data) const;   // the whole dataset
};

class Attribute : public Handle {
 public:
  using Handle::Handle;
  static Attribute create(const Handle& owner, const std::string& name, hid_t file_type,
                          const Dataspace& space);
  static Attribute open(const Handle& owner, const std::string& name);
  void write(hid_t memory_type, const void* data);
  std::string read_string() const;  // a scalar string attribute, variable or fixed length
};

// True if every link of the relative or absolute path exists below loc.
bool exists(const Handle& loc, const std::string& path);

// Scalar attributes on owner, replacing one of the same name.
void write_attribute(const Handle& owner, const std::string& name, const std::string& value);
void write_attribute(const Handle& owner, const std::string& name, double value);

// Read-only open; a file left by a killed SWMR writer (whose superblock still says "open for writing")
// is opened in SWMR-read mode instead.
File open_for_reading(const std::string& path);

}  // namespace floatdyn::hdf5

namespace floatdyn {

// The whole dataset as doubles, row-major; its dimensions in *dims when given.
std::vector<double> read_dataset(const std::string& file, const std::string& path,
                                 std::vector<hsize_t>* dims = nullptr);
// A string attribute (variable or fixed length) of the object at object_path ("/" for the root).
std::string read_string_attribute(const std::string& file, const std::string& object_path,
                                  const std::string& name);
// The names of the members of a group ("mooring" -> line1, line2, ...), in name order; empty if absent.
std::vector<std::string> group_members(const std::string& file, const std::string& group_path);

}  // namespace floatdyn
