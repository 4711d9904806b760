#pragma once
// Raw voxel payloads: element types, byte orders, and checked reads.
#include <cstdint>
#include <string>
#include <vector>

#include "pvr/core/volume.hpp"

namespace pvr {

enum class ScalarType { U8, I8, U16, I16, U32, I32, F32, F64 };
enum class ByteOrder { Little, Big };

std::size_t scalar_size(ScalarType type);
std::string scalar_type_name(ScalarType type);  // "int16" (scalar_type_names.cpp, with every format's spelling)

// Whole file as bytes; throws InputError if it cannot be read.
std::vector<std::uint8_t> read_file_bytes(const std::string& path);
// The data file a detached header names (NRRD's "data file", MetaImage's
// ElementDataFile): its errors name the header and the field too, as
// "HEADER: data file 'NAME': PATH: is a directory, expected a file".
std::vector<std::uint8_t> read_detached_data(const std::string& header, const std::string& field,
                                             const std::string& name, const std::string& path);

// Refuses, before anything is allocated, `values` elements that the `available`
// bytes left in `file` cannot hold at `min_bytes_each` bytes each (text: a digit
// and a separator, 2; run-length data: its best ratio): "truncated: WHAT: N
// values need at least M bytes, the file has K left". Claims under 16 MiB (at 8
// bytes a value) pass: the reader then finds the exact line or offset where the data ends.
void check_room(std::uint64_t values, double min_bytes_each, std::uint64_t available, const std::string& file,
                const std::string& what);

// Where a payload of `payload_bytes` starts: `skip` bytes after `start`, or,
// with skip -1 (NRRD's byte skip, MetaImage's HeaderSize), at the end of the data.
std::uint64_t payload_offset(const std::vector<std::uint8_t>& data, std::uint64_t start, long long skip,
                             std::uint64_t payload_bytes, const std::string& file);

// Converts `count` elements starting at bytes[offset] into volume.values
// (allocated here, after the checks: `volume` needs only its dims set).
// Checks first that the payload is all there ("truncated: expected ... found ...")
// and, for float types, that every value is finite (naming the offset of the first that is not).
// With exact_size, bytes beyond the payload are also an error: the header lied about the size.
void decode_voxels(const std::vector<std::uint8_t>& bytes, std::uint64_t offset, ScalarType type, ByteOrder order,
                   Volume& volume, const std::string& file, bool exact_size);

}  // namespace pvr
