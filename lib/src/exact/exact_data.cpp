#include "exact/exact_data.hpp"

#include <cstring>
#include <sstream>

#include "filter/filter_registry.hpp"

namespace bccspline::detail {

const ExactData* exact_data(const Filter& filter) {
  const FilterEntry& entry = registry_entry(filter);
  return entry.exact == ExactForm::data ? entry.data : nullptr;
}

const ExactData* exact_data_of(const std::string& filter) {
  const FilterEntry* entry = find_registry_entry(filter);
  return entry ? entry->data : nullptr;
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
