#pragma once
// libbccspline (target bccspline::bccspline): reconstruction and rendering of volumes sampled on
// the body-centred cubic lattice. This is the one header to include.
//
//   #include <bccspline/bccspline.hpp>
//
//   bccspline::Context context;                                  // PoCL's CPU device by default
//   bccspline::Volume volume = bccspline::read_volume("head_bcc.nrrd");
//   bccspline::Reconstructor reconstruct(context, bccspline::Filter::parse("bcc3"), volume);
//   std::vector<float> values = reconstruct.values({{0.1f, 0.2f, 0.3f}});
//
// A complete program is examples/cpp/reconstruct.cpp; every header is described in docs/api.md.
// Where to start:
//   reconstruct.hpp    Reconstructor: f̃ and ∇f̃ at points, by a kernel table or the exact method
//   render.hpp         Renderer: shaded isosurfaces and DVR frames of a volume
//   volume.hpp         Volume: samples on a BCC or CC lattice; volume_io.hpp reads and writes them
//   filter.hpp         Filter: the BCC-splines bcc0…bcc5, the box splines, CC B-splines
//   prefilter.hpp      interpolating and quasi-interpolating coefficients
//   resample.hpp       CC → BCC by the ideal low-pass, CC → CC
//   context.hpp        Context: one OpenCL device, its queue and programs
//
// The paper-study helpers (analytic test signals, angular errors, reference path, error figures,
// contact sheets, the figures' camera) are a library of their own: <bccspline/study.hpp>, target
// bccspline::study. The headers of bccspline/advanced/ (the library's all-or-none output files
// and the removal of temporary files on a signal, for programs built on it) are included by
// name, not from here.

// Data and devices
#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "bccspline/lattice.hpp"
#include "bccspline/version.hpp"
#include "bccspline/volume.hpp"
#include "bccspline/volume_io.hpp"
#include "bccspline/image.hpp"
#include "bccspline/image_io.hpp"

// Filters and their tables
#include "bccspline/filter.hpp"
#include "bccspline/frequency_response.hpp"
#include "bccspline/truncated_octahedron.hpp"
#include "bccspline/table.hpp"
#include "bccspline/table_layout.hpp"
#include "bccspline/derivative_table.hpp"
#include "bccspline/derivative_layout.hpp"

// Reconstruction
#include "bccspline/kernel_method.hpp"
#include "bccspline/neighbours.hpp"
#include "bccspline/prefilter.hpp"
#include "bccspline/reconstruct.hpp"
#include "bccspline/gradient_reconstruct.hpp"
#include "bccspline/precise.hpp"
#include "bccspline/resample.hpp"

// Rendering
#include "bccspline/camera.hpp"
#include "bccspline/transfer_function.hpp"
#include "bccspline/render.hpp"
#include "bccspline/tiled_render.hpp"
