#include "reconstruct/exact_data.hpp"

#include <cstring>
#include <sstream>

namespace bccspline::detail {

namespace {

// Every filter with a data form; `data_driven` when the exact method uses it (the others keep
// their generated header, and their data form serves the tests that compare the two).
struct Entry {
  const ExactData* data;
  bool data_driven;
};

const Entry kEntries[] = {
    {&exact_data_bcc2, false},
    {&exact_data_bcc3, true},
};

}  // namespace

const ExactData* exact_data(const Filter& filter) {
  for (const Entry& e : kEntries)
    if (e.data_driven && filter.name() == e.data->filter) return e.data;
  return nullptr;
}

const ExactData* exact_data_of(const std::string& filter) {
  for (const Entry& e : kEntries)
    if (filter == e.data->filter) return e.data;
  return nullptr;
}

std::string exact_data_build_options(const ExactData& data) {
  std::ostringstream o;
  o << "-DEXACT_DATA=1 -DEXACT_DATA_DEGREE=" << data.degree << " -DEXACT_DATA_STRIDE=" << data.stride
    << " -DEXACT_DATA_SUPPORT=" << data.support_planes << " -DEXACT_DATA_TREE=" << data.tree_offset
    << " -DEXACT_DATA_PIECES=" << data.piece_offset << " -DEXACT_DATA_SIZE=" << data.size
    << " -DEXACT_DATA_GRID=" << data.grid << " -DEXACT_DATA_SCALE=" << data.scale << ".0";
  return o.str();
}

std::vector<unsigned char> exact_data_bytes(const ExactData& data, bool as_double) {
  const std::size_t numbers = static_cast<std::size_t>(data.size) * (as_double ? sizeof(double) : sizeof(float));
  std::vector<unsigned char> bytes(numbers + static_cast<std::size_t>(data.code_count) * sizeof(int));
  std::memcpy(bytes.data(), as_double ? static_cast<const void*>(data.values_double) : data.values, numbers);
  std::memcpy(bytes.data() + numbers, data.codes, static_cast<std::size_t>(data.code_count) * sizeof(int));
  return bytes;
}

}  // namespace bccspline::detail
