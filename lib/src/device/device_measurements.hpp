#pragma once
#include <optional>
#include <string>

#include "bccspline/context.hpp"

// Figures measured on one device (how fast one kernel method runs against another), kept so
// that a measurement runs once per device rather than once per process: in memory for the life
// of the process, and in one small text file per device in the cache folder
// (core/cache_directory.hpp) when that is enabled.
//
// The file is filed under the device's identity (platform, name, OpenCL and driver versions) and
// the library version, which its header repeats; a file whose header does not match, and a line
// that does not parse, are ignored. It is written whole under a temporary name and renamed, so a
// reader never sees half a file; two processes recording at once may lose one another's new
// line, which costs only that measurement again. Best effort, as the table cache: a folder that
// cannot be written costs the measurement next time, never an error (measurement_write_failure
// says why, for a caller that promised its user a record). Every figure is a ratio of speeds: a
// value that is not positive or lies beyond 1e-6 … 1e6 is refused when recorded and ignored as a
// damaged line when read.
namespace bccspline::detail {

// What the measurements of `device` are filed under.
std::string device_identity(const DeviceInfo& device);
// The figure recorded for `key` on this device (in this process or an earlier one), if any.
std::optional<double> recalled_measurement(const DeviceInfo& device, const std::string& key);
// Records `value` under `key` (no white space in it) for this device, replacing an earlier one.
void record_measurement(const DeviceInfo& device, const std::string& key, double value);
// Why the last record_measurement of this device could not write its file (the error's
// message); empty when that write succeeded, none was made, or the cache is disabled.
std::string measurement_write_failure(const DeviceInfo& device);
// The file the figures of this device are recorded in; empty when the cache is disabled.
std::string measurement_file(const DeviceInfo& device);
// Forgets what this process holds in memory (the files stay), so that the next recall reads them.
void forget_measurements_in_memory();

}  // namespace bccspline::detail
