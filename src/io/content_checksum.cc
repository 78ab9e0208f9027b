// Content checksums of results files (see content_checksum.h).
#include "io/content_checksum.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "common/hash.h"
#include "io/hdf5_handle.h"

namespace aquasim::io {
namespace {

// One field of a row in memory: its bytes, or a variable-length string.
struct Field {
  std::size_t offset = 0;
  std::size_t size = 0;
  bool text = false;
};

// The fields of memory type `type` at `offset`, compounds flattened.
void FlattenFields(hid_t type, std::size_t offset, std::vector<Field>& fields) {
  if (H5Tget_class(type) == H5T_COMPOUND) {
    const int members = H5Tget_nmembers(type);
    for (int m = 0; m < members; ++m) {
      const H5Handle member(H5Tget_member_type(type, static_cast<unsigned>(m)), H5Tclose);
      FlattenFields(member.get(), offset + H5Tget_member_offset(type, static_cast<unsigned>(m)),
                    fields);
    }
    return;
  }
  const bool text = H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) > 0;
  fields.push_back({offset, H5Tget_size(type), text});
}

// Numbers by their little-endian bytes, whatever the host.
void AddNumber(Fnv1a64Stream& hash, const unsigned char* bytes, std::size_t size) {
  if constexpr (std::endian::native == std::endian::little) {
    hash.Add(bytes, size);
  } else {
    for (std::size_t i = size; i-- > 0;) hash.Add(bytes + i, 1);
  }
}

void AddRows(Fnv1a64Stream& hash, const std::vector<Field>& fields, const unsigned char* rows,
             std::size_t count, std::size_t row_size) {
  for (std::size_t r = 0; r < count; ++r) {
    const unsigned char* row = rows + r * row_size;
    for (const Field& field : fields) {
      if (!field.text) {
        AddNumber(hash, row + field.offset, field.size);
        continue;
      }
      const char* text = nullptr;
      std::memcpy(&text, row + field.offset, sizeof(text));
      const std::uint64_t length = text == nullptr ? ~std::uint64_t{0} : std::strlen(text);
      hash.Add(&length, sizeof(length));
      if (text != nullptr) hash.Add(text, static_cast<std::size_t>(length));
    }
  }
}

// Every value of a (scalar or 1-D) dataset, in blocks of rows.
void AddDatasetValues(Fnv1a64Stream& hash, hid_t dataset, const std::string& path,
                      const std::string& name) {
  const H5Handle stored(H5Dget_type(dataset), H5Tclose);
  const H5Handle memory(H5Tget_native_type(stored.get(), H5T_DIR_ASCEND), H5Tclose);
  std::vector<Field> fields;
  FlattenFields(memory.get(), 0, fields);
  const std::size_t row_size = H5Tget_size(memory.get());
  const H5Handle space(H5Dget_space(dataset), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  hsize_t rows = 1;
  if (rank == 1) H5Sget_simple_extent_dims(space.get(), &rows, nullptr);
  constexpr hsize_t kBlock = 4096;
  std::vector<unsigned char> buffer;
  for (hsize_t first = 0; first < rows; first += kBlock) {
    const hsize_t count = std::min(kBlock, rows - first);
    buffer.assign(count * row_size, 0);
    H5Handle memory_space(H5Screate(H5S_SCALAR), H5Sclose);
    if (rank == 1) {
      H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, &first, nullptr, &count, nullptr);
      memory_space = H5Handle(H5Screate_simple(1, &count, nullptr), H5Sclose);
    }
    if (H5Dread(dataset, memory.get(), memory_space.get(), rank == 1 ? space.get() : H5S_ALL,
                SmallConversionBuffer().get(), buffer.data()) < 0) {
      throw IoError(path + ": /" + name + " cannot be read (corrupted)");
    }
    AddRows(hash, fields, buffer.data(), count, row_size);
    H5Dvlen_reclaim(memory.get(), memory_space.get(), H5P_DEFAULT, buffer.data());
  }
}

// An attribute's name and value.
void AddAttribute(Fnv1a64Stream& hash, hid_t object, const std::string& name,
                  const std::string& path) {
  const H5Handle attribute(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  CheckH5(attribute.get(), path, "attribute open");
  const H5Handle stored(H5Aget_type(attribute.get()), H5Tclose);
  const H5Handle memory(H5Tget_native_type(stored.get(), H5T_DIR_ASCEND), H5Tclose);
  const H5Handle space(H5Aget_space(attribute.get()), H5Sclose);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  const std::size_t row_size = H5Tget_size(memory.get());
  std::vector<unsigned char> buffer(static_cast<std::size_t>(count) * row_size);
  if (count > 0 && H5Aread(attribute.get(), memory.get(), buffer.data()) < 0) {
    throw IoError(path + ": attribute " + name + " cannot be read (corrupted)");
  }
  std::vector<Field> fields;
  FlattenFields(memory.get(), 0, fields);
  hash.Add(name.c_str(), name.size() + 1);
  AddRows(hash, fields, buffer.data(), static_cast<std::size_t>(count), row_size);
  if (count > 0) H5Dvlen_reclaim(memory.get(), space.get(), H5P_DEFAULT, buffer.data());
}

std::vector<std::string> AttributeNames(hid_t object) {
  std::vector<std::string> names;
  H5Aiterate2(
      object, H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
        if (std::strcmp(name, kContentChecksum) != 0) {
          static_cast<std::vector<std::string>*>(data)->emplace_back(name);
        }
        return 0;
      },
      &names);
  return names;
}

// The checksum of object `name` ("" for the root), open as `object`.
std::uint64_t ChecksumOf(hid_t object, const std::string& name, const std::string& path) {
  Fnv1a64Stream hash;
  for (const std::string& attribute : AttributeNames(object)) {
    AddAttribute(hash, object, attribute, path);
  }
  if (H5Iget_type(object) == H5I_DATASET) {
    const H5Handle space(H5Dget_space(object), H5Sclose);
    hsize_t dims[H5S_MAX_RANK] = {};
    const int rank = H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    hash.Add(&rank, sizeof(rank));
    hash.Add(dims, sizeof(hsize_t) * static_cast<std::size_t>(std::max(rank, 0)));
    if (rank <= 1) AddDatasetValues(hash, object, path, name);
  }
  return hash.value();
}

// Calls `visit(object, name)` for the root and every object below it.
template <class Visit>
void ForEachObject(hid_t file, const std::string& path, Visit&& visit) {
  {
    const H5Handle root(H5Oopen(file, "/", H5P_DEFAULT), H5Oclose);
    visit(CheckH5(root.get(), path, "root open"), std::string());
  }
  std::vector<std::string> names;
  const herr_t status = H5Lvisit(
      file, H5_INDEX_NAME, H5_ITER_INC,
      [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->emplace_back(name);
        return 0;
      },
      &names);
  if (status < 0) throw IoError(path + ": its groups cannot be listed (corrupted)");
  for (const std::string& name : names) {
    const H5Handle object(H5Oopen(file, name.c_str(), H5P_DEFAULT), H5Oclose);
    if (!object.valid()) throw IoError(path + ": /" + name + " cannot be opened (corrupted)");
    visit(object.get(), name);
  }
}

std::uint64_t ReadChecksum(hid_t object, const std::string& path, const std::string& name) {
  const H5Handle attribute(H5Aopen(object, kContentChecksum, H5P_DEFAULT), H5Aclose);
  std::uint64_t value = 0;
  if (!attribute.valid() || H5Aread(attribute.get(), H5T_NATIVE_UINT64, &value) < 0) {
    throw IoError(path + ": /" + name + " has no readable content checksum (corrupted)");
  }
  return value;
}

}  // namespace

void WriteContentChecksums(hid_t file, const std::string& path) {
  ForEachObject(file, path, [&](hid_t object, const std::string& name) {
    const std::uint64_t value = ChecksumOf(object, name, path);
    if (H5Aexists(object, kContentChecksum) > 0) H5Adelete(object, kContentChecksum);
    const H5Handle scalar(H5Screate(H5S_SCALAR), H5Sclose);
    const H5Handle attribute(
        H5Acreate2(object, kContentChecksum, H5T_STD_U64LE, scalar.get(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose);
    CheckH5(H5Awrite(CheckH5(attribute.get(), path, "checksum create"), H5T_NATIVE_UINT64, &value),
            path, "checksum write");
  });
}

bool HasContentChecksums(hid_t file) { return H5Aexists(file, kContentChecksum) > 0; }

bool VerifyContentChecksums(hid_t file, const std::string& path) {
  if (!HasContentChecksums(file)) return false;
  ForEachObject(file, path, [&](hid_t object, const std::string& name) {
    if (H5Aexists(object, kContentChecksum) <= 0) {
      throw IoError(path + ": /" + name + " has no content checksum (corrupted)");
    }
    if (ChecksumOf(object, name, path) != ReadChecksum(object, path, name)) {
      throw IoError(path + ": /" + name +
                    " is corrupted (content checksum mismatch: its values, strings or "
                    "attributes changed after it was written)");
    }
  });
  return true;
}

}  // namespace aquasim::io
