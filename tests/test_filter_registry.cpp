// The filter registry (lib/src/filter/filter_registry.cpp) against what the filters and their
// exact forms do: each fact it records is checked by evaluating the filter, not by restating it.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <string>

#include "filter/filter_registry.hpp"
#include "kernel_source.hpp"
#include "exact/exact_data.hpp"
#include "exact/exact_pointfold_data.hpp"
#include "support.hpp"

using namespace bccspline;
using detail::ExactForm;

TEST_CASE("the registry lists every filter once, in the order of Filter::all()", "[filter][registry]") {
  const auto& registry = detail::filter_registry();
  const std::vector<Filter> all = Filter::all();
  REQUIRE(registry.size() == all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    INFO(registry[i].name);
    const Filter parsed = Filter::parse(registry[i].name);
    CHECK(parsed == all[i]);
    CHECK(parsed.name() == registry[i].name);
    CHECK(parsed.family() == registry[i].family);
    CHECK(parsed.order() == registry[i].order);
    CHECK(&detail::registry_entry(parsed) == &registry[i]);
    CHECK(detail::find_registry_entry(registry[i].name) == &registry[i]);
  }
  CHECK(detail::find_registry_entry("bcc01") == nullptr);
}

TEST_CASE("the registry's spatial forms and interpolation hold for the filters", "[filter][registry]") {
  for (const detail::FilterEntry& e : detail::filter_registry()) {
    INFO(e.name);
    const Filter f = Filter::parse(e.name);
    CHECK(f.has_exact_spatial_form() == e.exact_spatial_form);
    if (!e.exact_spatial_form) {
      CHECK_THROWS_AS(f.exact_value({0.1, 0.2, 0.3}), InvalidArgument);
      // Only filters with a closed form are interpolating here; the others are smoother B-splines.
      CHECK_FALSE(e.interpolating);
      continue;
    }
    // Interpolating: φ(0) = 1 and φ = 0 at every other lattice point (units of h).
    bool interpolates = std::abs(f.exact_value({0, 0, 0}) - 1.0) < 1e-12;
    const int reach = static_cast<int>(std::ceil(f.half_width()));
    for (int i = -reach; i <= reach; ++i)
      for (int j = -reach; j <= reach; ++j)
        for (int k = -reach; k <= reach; ++k) {
          if (i == 0 && j == 0 && k == 0) continue;
          if (f.lattice() == Lattice::bcc) {
            // BCC: integer points and points at half-integers in all three coordinates.
            interpolates = interpolates && std::abs(f.exact_value({double(i), double(j), double(k)})) < 1e-12;
            interpolates =
                interpolates && std::abs(f.exact_value({i + 0.5, j + 0.5, k + 0.5})) < 1e-12;
          } else {
            interpolates = interpolates && std::abs(f.exact_value({double(i), double(j), double(k)})) < 1e-12;
          }
        }
    CHECK(interpolates == e.interpolating);
    CHECK(f.interpolating() == e.interpolating);
  }
}

TEST_CASE("the registry's exact forms name headers and data that exist for the filter", "[filter][registry]") {
  for (const detail::FilterEntry& e : detail::filter_registry()) {
    INFO(e.name);
    const Filter f = Filter::parse(e.name);
    CHECK(f.has_exact_method() == (e.exact != ExactForm::none));
    if (e.data) CHECK(std::string(e.data->filter) == e.name);
    CHECK((detail::exact_data(f) != nullptr) == (e.exact == ExactForm::data));
    CHECK(detail::exact_data_of(e.name) == e.data);
    switch (e.exact) {
      case ExactForm::none:
        CHECK(e.exact_header == nullptr);
        CHECK(e.data == nullptr);
        break;
      case ExactForm::indicator:
        CHECK(f.piecewise_constant());
        // The indicators run the same loop by either method.
        CHECK(e.exact_over_table.random == 1.0);
        CHECK(e.exact_over_table.ray == 1.0);
        break;
      case ExactForm::header: {
        REQUIRE(e.exact_header != nullptr);
        REQUIRE(std::strlen(e.exact_ident) > 0);
        // A generated header defines exact_<ident>_value_gradient; exact_cc.clh the B-spline taps.
        const std::string wanted = f.family() == Filter::Family::tensor_bspline
                                       ? "exact_bspline" + std::to_string(e.order) + "_taps"
                                       : "exact_" + std::string(e.exact_ident) + "_value_gradient";
        CHECK(std::strstr(e.exact_header->text, wanted.c_str()) != nullptr);
        break;
      }
      case ExactForm::data:
        REQUIRE(e.data != nullptr);
        CHECK(e.exact_header == nullptr);
        break;
    }
    // The point-fold form as data: beside a data form (its program reads both from one buffer),
    // never beside a generated point-fold header; of this filter and its degree, a stencil of
    // three integers per sample within its reach, columns for every sample a case reads.
    if (const detail::PointfoldData* pf = e.pointfold_data) {
      CHECK(e.exact == ExactForm::data);
      CHECK(e.pointfold_header == nullptr);
      CHECK(std::string(pf->filter) == e.name);
      CHECK(pf->degree == 3 * e.order);
      CHECK(pf->terms == (pf->degree + 1) * (pf->degree + 2) * (pf->degree + 3) / 6);
      CHECK(pf->columns % 8 == 0);
      CHECK(pf->columns >= pf->samples);
      CHECK(pf->samples <= pf->stencil);
      CHECK(pf->size == pf->matrix_offset + pf->cases * pf->terms * pf->columns);
      CHECK(pf->code_count == pf->index_offset + pf->cases * pf->columns);
      int reach = 0;
      for (int i = 0; i < 3 * pf->stencil; ++i) reach = std::max(reach, std::abs(pf->stencil_offsets[i]));
      CHECK(reach == pf->reach2);
      bool columns_in_stencil = true;
      for (int i = pf->index_offset; i < pf->code_count; ++i)
        columns_in_stencil = columns_in_stencil && pf->codes[i] >= 0 && pf->codes[i] < pf->stencil;
      CHECK(columns_in_stencil);
      CHECK(detail::pointfold_data(f) == pf);
    }
    if (e.exact != ExactForm::none) {
      CHECK(e.exact_over_table.random > 0);
      CHECK(e.exact_over_table.ray > 0);
    }
    CHECK(e.dvr_table_over_exact >= 0);
  }
}
