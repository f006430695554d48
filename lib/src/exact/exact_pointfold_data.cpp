#include "exact/exact_pointfold_data.hpp"

#include <cstring>
#include <sstream>

#include "filter/filter_registry.hpp"

namespace bccspline::detail {

const PointfoldData* pointfold_data(const Filter& filter) { return registry_entry(filter).pointfold_data; }

std::string pointfold_data_build_options(const PointfoldData& data, std::size_t offset) {
  std::ostringstream o;
  o << "-DEXACT_POINTFOLD_DATA=1 -DPOINTFOLD_DATA_OFFSET=" << offset << " -DPOINTFOLD_DATA_DEGREE=" << data.degree
    << " -DPOINTFOLD_DATA_TERMS=" << data.terms << " -DPOINTFOLD_DATA_COLUMNS=" << data.columns
    << " -DPOINTFOLD_DATA_MATRIX=" << data.matrix_offset << " -DPOINTFOLD_DATA_INDICES=" << data.index_offset
    << " -DPOINTFOLD_DATA_SIZE=" << data.size << " -DPOINTFOLD_STENCIL=" << data.stencil
    << " -DPOINTFOLD_REACH2=" << data.reach2 << " -DPOINTFOLD_SAMPLES=" << data.samples
    << " -DPOINTFOLD_CASES=" << data.cases << " -DPOINTFOLD_HAS_LANES=1 -DPOINTFOLD_HAS_CHANNELS=0"
    << " -DPOINTFOLD_STENCIL_LIST=";
  for (int i = 0; i < 3 * data.stencil; ++i) o << (i ? "," : "") << data.stencil_offsets[i];
  return o.str();
}

std::vector<unsigned char> pointfold_data_bytes(const PointfoldData& data) {
  const std::size_t numbers = static_cast<std::size_t>(data.size) * sizeof(float);
  std::vector<unsigned char> bytes(numbers + static_cast<std::size_t>(data.code_count) * sizeof(int));
  std::memcpy(bytes.data(), data.values, numbers);
  std::memcpy(bytes.data() + numbers, data.codes, static_cast<std::size_t>(data.code_count) * sizeof(int));
  return bytes;
}

}  // namespace bccspline::detail
