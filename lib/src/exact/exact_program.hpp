#pragma once
// The programs of the exact method (cl/reconstruct_exact.cl, cl/reconstruct_exact_double.cl,
// cl/raycast.cl with EXACT_METHOD): which headers of cl/exact/ they are built from, with which
// options, and for a data-driven filter the data array they read (exact/exact_data.hpp).
#include <cstring>
#include <string>
#include <vector>

#include "bccspline/error.hpp"
#include "bccspline/filter.hpp"
#include "device/context_impl.hpp"
#include "device/opencl.hpp"
#include "filter/filter_program.hpp"
#include "filter/filter_registry.hpp"
#include "exact/exact_data.hpp"
#include "exact/exact_pointfold_data.hpp"

namespace bccspline::detail {

// The filter's name in the functions of its exact header (exact_<ident>, exact_<ident>_value_gradient),
// from the filter registry; empty for the filters without a header of their own (bcc0's
// indicator is evaluated by common.clh, a data-driven filter by exact_data.clh).
inline std::string exact_ident(const Filter& filter) {
  if (!filter.has_exact_method())
    throw InvalidArgument("filter " + filter.name() + " has no exact method");
  if (exact_data(filter)) return "";
  return registry_entry(filter).exact_ident;
}

// What a program of the exact method needs: its build options (filter_build_options, then
// EXACT_IDENT, or EXACT_DATA and the layout), the headers between common.clh and the source
// (the filter's exact form: the generated cl/exact/generated/exact_<ident>.clh, the hand-written
// exact_cc.clh or the data evaluator exact_data.clh; then exact_reconstruct.clh), and the data
// array every exact kernel takes (`exact_data`): the data form's floats for a data-driven
// filter (then, for bcc3, its point-fold form as data), a one-number stand-in, never read, for the others; `data_double` likewise for the
// double programs when asked for.
struct ExactProgram {
  std::string options;
  std::vector<const KernelSource*> headers;
  cl::Buffer data;
  cl::Buffer data_double;
  // Points per work-item of the point kernels (exact_values, exact_values_gradients,
  // exact_neighbour_counts): 8 where the point-fold form has lanes (EXACT_POINTS_PER_ITEM,
  // cl/exact/exact_reconstruct.clh), kCaseSortedPoints where they skip cases, else 1.
  std::size_t points_per_item = 1;
};

// Points per work-item where the point-fold form's lanes skip the cases no lane lies in (bcc2,
// and the point-fold forms as data, bcc3):
// the work-item sorts them by case before it fills its lanes, eight at a time
// (cl/reconstruct_exact.cl), so that more points give groups of fewer cases, against private
// arrays that grow with them.
constexpr std::size_t kCaseSortedPoints = 128;
// The same for the point-fold forms as data (bcc3: 10 cases, each of them some 14 000 terms).
constexpr std::size_t kCaseSortedDataPoints = 256;

// How exact_reconstruct_at sums: by the point-fold form where the filter has one (one
// polynomial per point; generated, or as data for bcc3) and eight points per work-item where there are lanes for it, or
// neighbour by neighbour over the kernel's pieces, one point per work-item (the tests' oracle).
enum class ExactSum { fastest, per_neighbour };

// Whether the exact method reconstructs three more channels with the value in one pass
// (exact_reconstruct_channels_at, EXACT_HAS_CHANNELS in cl/exact/exact_reconstruct.clh): cc<n>
// by its separable weights, the point-fold forms that have a channels form
// (POINTFOLD_HAS_CHANNELS: box-linear, bcc1, box-cubic). The ray caster then interleaves its
// gradient volume with the value (cl/raycast.cl, CHANNELS_WITH_VALUE).
// Whether a generated header marks that its form has `feature` (`#define <feature> 1`): the
// generator writes what each point-fold form has (lanes, skipped cases, channels) so.
inline bool header_marks(const KernelSource& header, const char* feature) {
  return std::strstr(header.text, (std::string("#define ") + feature + " 1").c_str()) != nullptr;
}

// cc1 … cc3: separable sums, eight points per work-item in lanes, with three more channels.
inline bool separable_sums(const FilterEntry& entry) {
  return entry.family == Filter::Family::tensor_bspline && entry.exact == ExactForm::header && entry.order >= 1;
}

inline bool exact_reconstructs_channels(const Filter& filter) {
  const FilterEntry& entry = registry_entry(filter);
  if (entry.family == Filter::Family::tensor_bspline) return separable_sums(entry);
  return entry.pointfold_header && header_marks(*entry.pointfold_header, "POINTFOLD_HAS_CHANNELS");
}

// The exact program of `filter`, evaluated from `data` (by default the filter's own data form
// when it is data-driven, exact_data(filter); the tests pass bcc2's to compare the two forms).
inline ExactProgram exact_program(Context::Impl& cl, const Filter& filter, bool with_double = false,
                                  const ExactData* data = nullptr, ExactSum sum = ExactSum::fastest) {
  const std::string ident = exact_ident(filter);  // refuses a filter without an exact method
  if (!data) data = exact_data(filter);
  ExactProgram p;
  p.options = filter_build_options(filter);
  if (data) {
    p.options += " " + exact_data_build_options(*data);
    p.headers.push_back(&kernels::exact_data_clh);
    std::vector<unsigned char> bytes = exact_data_bytes(*data, false);
    // The point-fold form as data (bcc3) after the pieces in the same buffer: reconstruction by
    // it, kernel queries and the precise mode by the pieces.
    const PointfoldData* fold = sum == ExactSum::fastest ? registry_entry(filter).pointfold_data : nullptr;
    if (fold) {
      const std::vector<unsigned char> more = pointfold_data_bytes(*fold);
      p.options += " " + pointfold_data_build_options(*fold, bytes.size() / sizeof(float));
      bytes.insert(bytes.end(), more.begin(), more.end());
      p.headers.push_back(&kernels::exact_pointfold_clh);
      p.headers.push_back(&kernels::exact_pointfold_data_clh);
      p.points_per_item = kCaseSortedDataPoints;
      p.options += " -DEXACT_CASE_SORTED_POINTS=" + std::to_string(kCaseSortedDataPoints);
    }
    p.data = cl.buffer(CL_MEM_READ_ONLY, bytes.size(), "the exact pieces of " + filter.name(), bytes.data());
    if (with_double) {
      const std::vector<unsigned char> d = exact_data_bytes(*data, true);
      p.data_double = cl.buffer(CL_MEM_READ_ONLY, d.size(), "the exact pieces of " + filter.name() + " (double)",
                                d.data());
    }
  } else {
    if (!ident.empty()) p.options += " -DEXACT_IDENT=" + ident;
    // Only the filter's own header: bcc2's is about 1 MB.
    if (const KernelSource* header = registry_entry(filter).exact_header) p.headers.push_back(header);
    const KernelSource* pointfold = registry_entry(filter).pointfold_header;
    if (pointfold && sum == ExactSum::fastest) {
      p.options += " -DEXACT_POINTFOLD=1";
      p.headers.push_back(pointfold);
      p.headers.push_back(&kernels::exact_pointfold_clh);
      // The generated header says whether it has lanes.
      if (header_marks(*pointfold, "POINTFOLD_HAS_LANES")) p.points_per_item = 8;
      if (header_marks(*pointfold, "POINTFOLD_SKIPS_CASES")) {
        p.points_per_item = kCaseSortedPoints;
        p.options += " -DEXACT_CASE_SORTED_POINTS=" + std::to_string(kCaseSortedPoints);
      }
    }
    const double unused = 0.0;
    p.data = cl.buffer(CL_MEM_READ_ONLY, sizeof(float), "a stand-in for the exact pieces", &unused);
    if (with_double)
      p.data_double = cl.buffer(CL_MEM_READ_ONLY, sizeof(double), "a stand-in for the exact pieces", &unused);
  }
  // The separable sums of cc1 … cc3 take eight points per work-item in lanes too.
  const FilterEntry& entry = registry_entry(filter);
  if (separable_sums(entry) &&
      sum == ExactSum::fastest) {
    p.options += " -DEXACT_SEPARABLE_LANES=1";
    p.points_per_item = 8;
  }
  p.headers.push_back(&kernels::exact_reconstruct_clh);
  return p;
}

}  // namespace bccspline::detail
