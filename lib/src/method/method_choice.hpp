#pragma once
// Where the figures of a choice by measurement come from on a device (kernel_method.hpp): the
// kernel methods' (method_speed_ratios) and the DVR ones (dvr_speed_ratio, render.hpp)
// follow the same rule.
#include "bccspline/advanced/method_figures.hpp"
#include "bccspline/context.hpp"
#include "bccspline/kernel_method.hpp"

namespace bccspline::detail {

// PoCL's CPU device, where the reference figures built into the library were measured.
bool is_reference_device(const DeviceInfo& device);

enum class FigureSource {
  reference_only,           // BCCSPLINE_METHOD_CHOICE=reference
  recorded_else_reference,  // the reference device: recorded figures if any (bccspline calibrate)
  recorded_else_measure,    // any other device, or BCCSPLINE_METHOD_CHOICE=measure
};
// From BCCSPLINE_METHOD_CHOICE and the device; InvalidArgument for an unknown value of it.
FigureSource figure_source(const DeviceInfo& device);
// The figures a choice on `device` takes, given whether any are `recorded` for it: reference,
// recorded, or measured (measure them now), by figure_source.
MethodSpeedRatios::Source figures_to_use(const DeviceInfo& device, bool recorded);

}  // namespace bccspline::detail
