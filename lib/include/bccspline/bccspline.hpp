#pragma once
// Umbrella header of libbccspline.
#include "bccspline/context.hpp"
#include "bccspline/error.hpp"
#include "bccspline/filter.hpp"
#include "bccspline/reconstruct.hpp"
#include "bccspline/reference.hpp"
#include "bccspline/table.hpp"
#include "bccspline/table_layout.hpp"
#include "bccspline/truncated_octahedron.hpp"
#include "bccspline/version.hpp"
#include "bccspline/volume.hpp"
