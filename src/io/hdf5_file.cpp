#include "src/io/hdf5_file.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace floatdyn::hdf5 {

namespace {

// H5E_walk2_t: keeps the description of the innermost (first when walking upward) error.
herr_t keep_innermost(unsigned n, const H5E_error2_t* error, void* reason) {
  if (n == 0 && error->desc != nullptr) *static_cast<std::string*>(reason) = error->desc;
  return 0;
}

std::string attribute_object(const Handle& owner, const std::string& name) {
  return owner.object() + "@" + name;
}

PropertyList link_creation_with_parents() {
  PropertyList links(H5P_LINK_CREATE);
  check(H5Pset_create_intermediate_group(links.id(), 1), "H5Pset_create_intermediate_group", "");
  return links;
}

}  // namespace

void silence_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

void throw_error(const char* call, const std::string& object) {
  std::string reason;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_innermost, &reason);
  H5Eclear2(H5E_DEFAULT);
  std::string message = std::string(call) + " failed";
  if (!object.empty()) message += " for " + object;
  if (!reason.empty()) message += ": " + reason;
  throw std::runtime_error(message);
}

// ---------------------------------------------------------------------------------------------------
// Handle

Handle::Handle(hid_t id, Closer closer, const char* call, std::string file, std::string object)
    : id_(id), closer_(closer), file_(std::move(file)), object_(std::move(object)) {
  if (id_ < 0) throw_error(call, name());
}

Handle::Handle(Handle&& other) noexcept
    : id_(std::exchange(other.id_, H5I_INVALID_HID)),
      closer_(other.closer_),
      file_(std::move(other.file_)),
      object_(std::move(other.object_)) {}

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    if (is_open()) closer_(id_);
    id_ = std::exchange(other.id_, H5I_INVALID_HID);
    closer_ = other.closer_;
    file_ = std::move(other.file_);
    object_ = std::move(other.object_);
  }
  return *this;
}

Handle::~Handle() {
  if (is_open()) closer_(id_);
}

std::string Handle::below(const std::string& path) const {
  if (!path.empty() && path.front() == '/') return path;
  return object_ == "/" ? "/" + path : object_ + "/" + path;
}

void Handle::close() {
  if (!is_open()) return;
  const herr_t result = closer_(std::exchange(id_, H5I_INVALID_HID));
  check(result, "close", name());
}

// ---------------------------------------------------------------------------------------------------
// Property lists, types, spaces

PropertyList::PropertyList(hid_t list_class)
    : Handle(H5Pcreate(list_class), H5Pclose, "H5Pcreate", "", "") {}

Datatype Datatype::variable_string() {
  Datatype type(H5Tcopy(H5T_C_S1), H5Tclose, "H5Tcopy", "", "");
  check(H5Tset_size(type.id(), H5T_VARIABLE), "H5Tset_size", "");
  check(H5Tset_cset(type.id(), H5T_CSET_UTF8), "H5Tset_cset", "");
  return type;
}

Dataspace Dataspace::scalar() { return Dataspace(H5Screate(H5S_SCALAR), H5Sclose, "H5Screate", "", ""); }

Dataspace Dataspace::simple(const std::vector<hsize_t>& dims, const std::vector<hsize_t>& max_dims) {
  if (!max_dims.empty() && max_dims.size() != dims.size())
    throw std::invalid_argument("Dataspace::simple: dims and max_dims differ in rank");
  return Dataspace(H5Screate_simple(static_cast<int>(dims.size()), dims.data(),
                                    max_dims.empty() ? nullptr : max_dims.data()),
                   H5Sclose, "H5Screate_simple", "", "");
}

Dataspace Dataspace::of(const Handle& dataset) {
  return Dataspace(H5Dget_space(dataset.id()), H5Sclose, "H5Dget_space", dataset.file(), dataset.object());
}

std::vector<hsize_t> Dataspace::dims() const {
  const int rank = check(H5Sget_simple_extent_ndims(id()), "H5Sget_simple_extent_ndims", name());
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  check(H5Sget_simple_extent_dims(id(), dims.data(), nullptr), "H5Sget_simple_extent_dims", name());
  return dims;
}

void Dataspace::select(const std::vector<hsize_t>& start, const std::vector<hsize_t>& count) {
  check(H5Sselect_hyperslab(id(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
        "H5Sselect_hyperslab", name());
}

// ---------------------------------------------------------------------------------------------------
// Files, groups, objects

File File::create(const std::string& path, const PropertyList& access, const std::string& name) {
  silence_errors();
  return File(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.id()), H5Fclose, "H5Fcreate",
              name.empty() ? path : name, "/");
}

File File::open(const std::string& path, unsigned flags, hid_t access) {
  silence_errors();
  return File(H5Fopen(path.c_str(), flags, access), H5Fclose, "H5Fopen", path, "/");
}

void File::flush() { check(H5Fflush(id(), H5F_SCOPE_LOCAL), "H5Fflush", name()); }

void File::start_swmr_write() { check(H5Fstart_swmr_write(id()), "H5Fstart_swmr_write", name()); }

Group Group::create(const Handle& parent, const std::string& path) {
  const PropertyList links = link_creation_with_parents();
  return Group(H5Gcreate2(parent.id(), path.c_str(), links.id(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
               "H5Gcreate2", parent.file(), parent.below(path));
}

Group Group::open(const Handle& parent, const std::string& path) {
  return Group(H5Gopen2(parent.id(), path.c_str(), H5P_DEFAULT), H5Gclose, "H5Gopen2", parent.file(),
               parent.below(path));
}

Object Object::open(const Handle& parent, const std::string& path) {
  return Object(H5Oopen(parent.id(), path.c_str(), H5P_DEFAULT), H5Oclose, "H5Oopen", parent.file(),
                parent.below(path));
}

bool exists(const Handle& loc, const std::string& path) {
  std::string prefix = !path.empty() && path.front() == '/' ? "/" : "";
  std::size_t begin = 0;
  while (begin < path.size()) {
    const std::size_t end = std::min(path.find('/', begin), path.size());
    if (end > begin) {
      if (!prefix.empty() && prefix.back() != '/') prefix += '/';
      prefix += path.substr(begin, end - begin);
      if (check(H5Lexists(loc.id(), prefix.c_str(), H5P_DEFAULT), "H5Lexists", loc.below(prefix)) <= 0)
        return false;
    }
    begin = end + 1;
  }
  return true;
}

// ---------------------------------------------------------------------------------------------------
// Datasets

Dataset Dataset::create(const Handle& parent, const std::string& path, hid_t file_type,
                        const Dataspace& space, hid_t create_list) {
  const PropertyList links = link_creation_with_parents();
  return Dataset(H5Dcreate2(parent.id(), path.c_str(), file_type, space.id(), links.id(), create_list,
                            H5P_DEFAULT),
                 H5Dclose, "H5Dcreate2", parent.file(), parent.below(path));
}

Dataset Dataset::open(const Handle& parent, const std::string& path) {
  return Dataset(H5Dopen2(parent.id(), path.c_str(), H5P_DEFAULT), H5Dclose, "H5Dopen2", parent.file(),
                 parent.below(path));
}

void Dataset::set_extent(const std::vector<hsize_t>& dims) {
  check(H5Dset_extent(id(), dims.data()), "H5Dset_extent", name());
}

void Dataset::write(hid_t memory_type, const Dataspace& memory, const Dataspace& selection,
                    const void* data) {
  check(H5Dwrite(id(), memory_type, memory.id(), selection.id(), H5P_DEFAULT, data), "H5Dwrite", name());
}

void Dataset::write(hid_t memory_type, const void* data) {
  check(H5Dwrite(id(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "H5Dwrite", name());
}

void Dataset::read(hid_t memory_type, void* data) const {
  check(H5Dread(id(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "H5Dread", name());
}

// ---------------------------------------------------------------------------------------------------
// Attributes

Attribute Attribute::create(const Handle& owner, const std::string& name, hid_t file_type,
                            const Dataspace& space) {
  return Attribute(H5Acreate2(owner.id(), name.c_str(), file_type, space.id(), H5P_DEFAULT, H5P_DEFAULT),
                   H5Aclose, "H5Acreate2", owner.file(), attribute_object(owner, name));
}

Attribute Attribute::open(const Handle& owner, const std::string& name) {
  return Attribute(H5Aopen(owner.id(), name.c_str(), H5P_DEFAULT), H5Aclose, "H5Aopen", owner.file(),
                   attribute_object(owner, name));
}

void Attribute::write(hid_t memory_type, const void* data) {
  check(H5Awrite(id(), memory_type, data), "H5Awrite", name());
}

std::string Attribute::read_string() const {
  const Datatype type(H5Aget_type(id()), H5Tclose, "H5Aget_type", file(), object());
  const Dataspace space(H5Aget_space(id()), H5Sclose, "H5Aget_space", file(), object());
  if (H5Tget_class(type.id()) != H5T_STRING ||
      check(H5Sget_simple_extent_npoints(space.id()), "H5Sget_simple_extent_npoints", name()) != 1)
    throw std::runtime_error(name() + ": not a single string");
  if (check(H5Tis_variable_str(type.id()), "H5Tis_variable_str", name()) > 0) {
    char* value = nullptr;
    check(H5Aread(id(), type.id(), &value), "H5Aread", name());
    std::string text = value != nullptr ? value : "";
    H5Dvlen_reclaim(type.id(), space.id(), H5P_DEFAULT, &value);
    return text;
  }
  std::string text(H5Tget_size(type.id()), '\0');
  check(H5Aread(id(), type.id(), text.data()), "H5Aread", name());
  return text.substr(0, text.find('\0'));
}

void write_attribute(const Handle& owner, const std::string& name, const std::string& value) {
  if (check(H5Aexists(owner.id(), name.c_str()), "H5Aexists", attribute_object(owner, name)) > 0)
    check(H5Adelete(owner.id(), name.c_str()), "H5Adelete", attribute_object(owner, name));
  const Datatype type = Datatype::variable_string();
  Attribute attribute = Attribute::create(owner, name, type.id(), Dataspace::scalar());
  const char* text = value.c_str();
  attribute.write(type.id(), &text);
}

void write_attribute(const Handle& owner, const std::string& name, double value) {
  if (check(H5Aexists(owner.id(), name.c_str()), "H5Aexists", attribute_object(owner, name)) > 0)
    check(H5Adelete(owner.id(), name.c_str()), "H5Adelete", attribute_object(owner, name));
  Attribute attribute = Attribute::create(owner, name, H5T_IEEE_F64LE, Dataspace::scalar());
  attribute.write(H5T_NATIVE_DOUBLE, &value);
}

File open_for_reading(const std::string& path) {
  try {
    return File::open(path, H5F_ACC_RDONLY);
  } catch (const std::runtime_error& plain_failure) {
    try {
      return File::open(path, H5F_ACC_RDONLY | H5F_ACC_SWMR_READ);
    } catch (const std::runtime_error&) {
      throw plain_failure;
    }
  }
}

}  // namespace floatdyn::hdf5

namespace floatdyn {

std::vector<double> read_dataset(const std::string& file, const std::string& path,
                                 std::vector<hsize_t>* dims) {
  const hdf5::File h5 = hdf5::open_for_reading(file);
  const hdf5::Dataset dataset = hdf5::Dataset::open(h5, path);
  const std::vector<hsize_t> shape = hdf5::Dataspace::of(dataset).dims();
  hsize_t count = 1;
  for (const hsize_t n : shape) count *= n;
  std::vector<double> values(count);
  if (count > 0) dataset.read(H5T_NATIVE_DOUBLE, values.data());
  if (dims != nullptr) *dims = shape;
  return values;
}

std::string read_string_attribute(const std::string& file, const std::string& object_path,
                                  const std::string& name) {
  const hdf5::File h5 = hdf5::open_for_reading(file);
  const hdf5::Object object = hdf5::Object::open(h5, object_path);
  return hdf5::Attribute::open(object, name).read_string();
}

namespace {

herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->emplace_back(name);
  return 0;
}

}  // namespace

std::vector<std::string> group_members(const std::string& file, const std::string& group_path) {
  const hdf5::File h5 = hdf5::open_for_reading(file);
  std::vector<std::string> names;
  if (H5Lexists(h5.id(), group_path.c_str(), H5P_DEFAULT) <= 0) return names;
  const hdf5::Object group = hdf5::Object::open(h5, group_path);
  hsize_t index = 0;
  H5Literate(group.id(), H5_INDEX_NAME, H5_ITER_INC, &index, collect_name, &names);
  return names;
}

}  // namespace floatdyn
