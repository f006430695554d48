// Volume files: NIfTI-1 (.nii, .nii.gz), NRRD round trips, raw files, and every bad input the
// readers must reject with an Error naming the file and the problem.
#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

extern "C" {
#include <nifti1_io.h>
}

#include "bccspline/study.hpp"
#include "support.hpp"

using namespace bccspline;

namespace {

// A scratch folder per test case, removed with everything in it.
class ScratchDir {
 public:
  ScratchDir() {
    char pattern[] = "/tmp/bccspline-io-XXXXXX";
    REQUIRE(::mkdtemp(pattern) != nullptr);
    path_ = pattern;
  }
  ~ScratchDir() {
    for (const std::string& name : entries()) std::remove((path_ + "/" + name).c_str());
    ::rmdir(path_.c_str());
  }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }
  // Every entry except . and .., hidden ones included (a leftover temporary file is hidden).
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    if (DIR* d = ::opendir(path_.c_str())) {
      while (dirent* e = ::readdir(d))
        if (std::strcmp(e->d_name, ".") && std::strcmp(e->d_name, "..")) names.push_back(e->d_name);
      ::closedir(d);
    }
    return names;
  }

 private:
  std::string path_;
};

using Bytes = std::vector<unsigned char>;

void write_file(const std::string& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  REQUIRE(out.good());
}

Bytes read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

void write_gzip(const std::string& path, const Bytes& bytes) {
  gzFile f = gzopen(path.c_str(), "wb");
  REQUIRE(f != nullptr);
  REQUIRE(gzwrite(f, bytes.data(), static_cast<unsigned>(bytes.size())) == static_cast<int>(bytes.size()));
  REQUIRE(gzclose(f) == Z_OK);
}

// A single-file NIfTI-1 image (header, 4-byte extender, data), built by hand so the tests do not
// depend on the reader's own library to produce their input.
struct NiftiSpec {
  int datatype = DT_UINT8;
  int bitpix = 8;
  std::vector<int> dims{2, 3, 4};
  float pixdim[3] = {1.5f, 1.5f, 1.5f};
  float slope = 0.0f, inter = 0.0f;
  int xyz_units = NIFTI_UNITS_MM;
  bool big_endian = false;
};

Bytes nifti_bytes(const NiftiSpec& spec, const Bytes& data) {
  nifti_1_header h;
  std::memset(&h, 0, sizeof h);
  h.sizeof_hdr = 348;
  h.dim[0] = static_cast<short>(spec.dims.size());
  for (std::size_t d = 0; d < spec.dims.size(); ++d) h.dim[d + 1] = static_cast<short>(spec.dims[d]);
  for (std::size_t d = spec.dims.size() + 1; d < 8; ++d) h.dim[d] = 1;
  h.datatype = static_cast<short>(spec.datatype);
  h.bitpix = static_cast<short>(spec.bitpix);
  h.pixdim[0] = 1.0f;
  for (int d = 0; d < 3; ++d) h.pixdim[d + 1] = spec.pixdim[d];
  h.vox_offset = 352.0f;
  h.scl_slope = spec.slope;
  h.scl_inter = spec.inter;
  h.xyzt_units = static_cast<char>(spec.xyz_units);
  std::memcpy(h.magic, "n+1", 4);
  if (spec.big_endian) swap_nifti_header(&h, 1);  // this machine is little-endian
  Bytes out(352 + data.size(), 0);  // header, then the 4-byte extender (0: no extensions)
  std::memcpy(out.data(), &h, sizeof h);
  if (!data.empty()) std::memcpy(out.data() + 352, data.data(), data.size());
  return out;
}

template <typename T>
Bytes as_bytes(const std::vector<T>& values, bool big_endian = false) {
  Bytes out(values.size() * sizeof(T));
  std::memcpy(out.data(), values.data(), out.size());
  if (big_endian)
    for (std::size_t i = 0; i < out.size(); i += sizeof(T)) std::reverse(out.begin() + i, out.begin() + i + sizeof(T));
  return out;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

Volume random_volume(Lattice lattice, std::array<int, 3> dims, unsigned seed) {
  Volume v;
  v.lattice = lattice;
  v.dims = dims;
  v.spacing = 1.0 / 3.0;                      // not exactly representable: tests the %.17g round trip
  v.origin = {-1.0 / 7.0, 0.1, 12345.678901234567};
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::uint32_t> bits;
  v.samples.resize(v.size());
  for (float& x : v.samples) {
    // Random bit patterns (finite ones only), so every mantissa bit is exercised.
    do {
      std::uint32_t u = bits(rng);
      std::memcpy(&x, &u, sizeof x);
    } while (!std::isfinite(x));
  }
  v.samples[0] = -0.0f;
  v.samples[1] = std::numeric_limits<float>::denorm_min();
  return v;
}

void require_identical(const Volume& a, const Volume& b) {
  REQUIRE(a.lattice == b.lattice);
  REQUIRE(a.dims == b.dims);
  REQUIRE(std::memcmp(&a.spacing, &b.spacing, sizeof a.spacing) == 0);
  REQUIRE(std::memcmp(a.origin.data(), b.origin.data(), sizeof a.origin) == 0);
  REQUIRE(a.samples.size() == b.samples.size());
  REQUIRE(std::memcmp(a.samples.data(), b.samples.data(), a.samples.size() * sizeof(float)) == 0);
}

}  // namespace

TEST_CASE("voxel type names", "[volume_io]") {
  CHECK(parse_voxel_type("uint8") == VoxelType::uint8);
  CHECK(parse_voxel_type("uint16") == VoxelType::uint16);
  CHECK(parse_voxel_type("int16") == VoxelType::int16);
  CHECK(parse_voxel_type("float32") == VoxelType::float32);
  CHECK_THROWS_MATCHES(parse_voxel_type("float64"), InvalidArgument, testing::Says(Catch::Contains("unknown voxel type 'float64'")));
}

TEST_CASE("raw files: every type and byte order, exact values", "[volume_io]") {
  ScratchDir dir;
  RawFormat f;
  f.dims = {3, 2, 1};
  f.spacing = 0.5;

  write_file(dir / "u8.raw", {0, 1, 2, 127, 128, 255});
  f.type = VoxelType::uint8;
  Volume v = read_raw(dir / "u8.raw", f);
  CHECK(v.lattice == Lattice::cc);
  CHECK(v.dims == std::array<int, 3>{3, 2, 1});
  CHECK(v.spacing == 0.5);
  CHECK(v.origin == std::array<double, 3>{0, 0, 0});
  CHECK(v.samples == std::vector<float>{0, 1, 2, 127, 128, 255});

  std::vector<std::uint16_t> u16{0, 1, 256, 1000, 65535, 4660};
  f.type = VoxelType::uint16;
  for (bool big : {false, true}) {
    write_file(dir / "u16.raw", as_bytes(u16, big));
    f.big_endian = big;
    CHECK(read_raw(dir / "u16.raw", f).samples == std::vector<float>{0, 1, 256, 1000, 65535, 4660});
  }
  std::vector<std::int16_t> i16{-32768, -1, 0, 1, 32767, -300};
  f.type = VoxelType::int16;
  for (bool big : {false, true}) {
    write_file(dir / "i16.raw", as_bytes(i16, big));
    f.big_endian = big;
    CHECK(read_raw(dir / "i16.raw", f).samples == std::vector<float>{-32768, -1, 0, 1, 32767, -300});
  }
  std::vector<float> f32{-0.0f, 1.5f, -2.25f, 1e-40f, 3.4e38f, 0.1f};
  f.type = VoxelType::float32;
  for (bool big : {false, true}) {
    write_file(dir / "f32.raw", as_bytes(f32, big));
    f.big_endian = big;
    std::vector<float> got = read_raw(dir / "f32.raw", f).samples;
    REQUIRE(std::memcmp(got.data(), f32.data(), sizeof(float) * 6) == 0);
  }
}

TEST_CASE("raw files: bad input", "[volume_io]") {
  ScratchDir dir;
  RawFormat f;
  f.dims = {4, 4, 4};
  f.type = VoxelType::uint16;
  write_file(dir / "a.raw", Bytes(127, 0));
  CHECK_THROWS_MATCHES(read_raw(dir / "a.raw", f), FileError, testing::Says(Catch::Contains(dir / "a.raw") && Catch::Contains("file size 127 bytes") &&
                        Catch::Contains("4×4×4 voxels of 2 bytes = 128 bytes")));
  write_file(dir / "a.raw", Bytes(129, 0));
  CHECK_THROWS_MATCHES(read_raw(dir / "a.raw", f), FileError, testing::Says(Catch::Contains("file size 129 bytes")));
  CHECK_THROWS_MATCHES(read_raw(dir / "missing.raw", f), FileError, testing::Says(Catch::Contains(dir / "missing.raw") && Catch::Contains("No such file")));
  CHECK_THROWS_MATCHES(read_raw(dir.path(), f), FileError, testing::Says(Catch::Contains("it is a directory")));
  f.dims = {0, 4, 4};
  CHECK_THROWS_MATCHES(read_raw(dir / "a.raw", f), FileError, testing::Says(Catch::Contains("0×4×4 are not all positive")));
  f.dims = {5000, 1, 1};
  CHECK_THROWS_MATCHES(read_raw(dir / "a.raw", f), FileError, testing::Says(Catch::Contains("exceed the limit of 4096 per axis")));
  f.dims = {4096, 4096, 200};
  CHECK_THROWS_MATCHES(read_raw(dir / "a.raw", f), FileError, testing::Says(Catch::Contains("more than the limit of 2^31")));
  f.dims = {2, 2, 1};
  f.spacing = -1;
  write_file(dir / "b.raw", Bytes(8, 0));
  CHECK_THROWS_MATCHES(read_raw(dir / "b.raw", f), FileError, testing::Says(Catch::Contains("spacing must be a positive")));

  // NaN policy: refused, naming the first bad sample.
  f.spacing = 1;
  f.type = VoxelType::float32;
  f.dims = {2, 2, 2};
  std::vector<float> values(8, 1.0f);
  values[5] = std::numeric_limits<float>::quiet_NaN();
  values[7] = std::numeric_limits<float>::infinity();
  write_file(dir / "nan.raw", as_bytes(values));
  CHECK_THROWS_MATCHES(read_raw(dir / "nan.raw", f), FileError, testing::Says(Catch::Contains("sample 5 (x 1, y 0, z 1) is NaN") && Catch::Contains("not accepted")));
  values[5] = 0;
  write_file(dir / "inf.raw", as_bytes(values));
  CHECK_THROWS_MATCHES(read_raw(dir / "inf.raw", f), FileError, testing::Says(Catch::Contains("sample 7 (x 1, y 1, z 1) is infinite")));
}

TEST_CASE("NIfTI-1: voxel types, scaling, byte order, gzip", "[volume_io]") {
  ScratchDir dir;
  NiftiSpec spec;
  Bytes u8(24);
  for (int i = 0; i < 24; ++i) u8[i] = static_cast<unsigned char>(10 * i);
  write_file(dir / "a.nii", nifti_bytes(spec, u8));
  Volume v = read_volume(dir / "a.nii");
  CHECK(v.lattice == Lattice::cc);
  CHECK(v.dims == std::array<int, 3>{2, 3, 4});
  CHECK(v.spacing == 1.5);
  CHECK(v.origin == std::array<double, 3>{0, 0, 0});
  REQUIRE(v.samples.size() == 24);
  for (int i = 0; i < 24; ++i) CHECK(v.samples[i] == 10.0f * i);

  // scl_slope ≠ 0: value · slope + inter, computed in double then rounded once.
  spec.slope = 0.5f;
  spec.inter = -3.0f;
  write_file(dir / "scaled.nii", nifti_bytes(spec, u8));
  v = read_volume(dir / "scaled.nii");
  for (int i = 0; i < 24; ++i) CHECK(v.samples[i] == 5.0f * i - 3.0f);

  // int16, big-endian header and data; units in micrometres become millimetres.
  spec = NiftiSpec{};
  spec.datatype = DT_INT16;
  spec.bitpix = 16;
  spec.big_endian = true;
  spec.pixdim[0] = spec.pixdim[1] = spec.pixdim[2] = 250.0f;
  spec.xyz_units = NIFTI_UNITS_MICRON;
  std::vector<std::int16_t> i16(24);
  for (int i = 0; i < 24; ++i) i16[i] = static_cast<std::int16_t>(-1000 * i + 7);
  write_file(dir / "be.nii", nifti_bytes(spec, as_bytes(i16, true)));
  v = read_volume(dir / "be.nii");
  CHECK(v.spacing == 0.25);
  for (int i = 0; i < 24; ++i) CHECK(v.samples[i] == static_cast<float>(-1000 * i + 7));

  // float64 in a gzip stream, 4D with one time point; upper-case extension.
  spec = NiftiSpec{};
  spec.datatype = DT_FLOAT64;
  spec.bitpix = 64;
  spec.dims = {2, 3, 4, 1};
  std::vector<double> f64(24);
  for (int i = 0; i < 24; ++i) f64[i] = 0.125 * i - 1.0;
  write_gzip(dir / "b.NII.GZ", nifti_bytes(spec, as_bytes(f64)));
  v = read_volume(dir / "b.NII.GZ");
  CHECK(v.dims == std::array<int, 3>{2, 3, 4});
  for (int i = 0; i < 24; ++i) CHECK(v.samples[i] == static_cast<float>(0.125 * i - 1.0));

  // A 2D image is a volume one voxel thick.
  spec = NiftiSpec{};
  spec.dims = {4, 6};
  write_file(dir / "flat.nii", nifti_bytes(spec, u8));
  CHECK(read_volume(dir / "flat.nii").dims == std::array<int, 3>{4, 6, 1});
}

TEST_CASE("NIfTI-1: bad input", "[volume_io]") {
  ScratchDir dir;
  NiftiSpec spec;
  Bytes u8(24, 7);
  auto err = [&](const std::string& name) { return error_of([&] { read_volume(dir / name); }); };

  CHECK_THAT(err("missing.nii"), Catch::Contains(dir / "missing.nii") && Catch::Contains("No such file"));
  CHECK_THAT(err("missing.nii.gz"), Catch::Contains("cannot open: No such file"));

  // Truncated data: plain and gzip.
  Bytes full = nifti_bytes(spec, u8);
  write_file(dir / "short.nii", Bytes(full.begin(), full.end() - 5));
  CHECK_THAT(err("short.nii"), Catch::Contains(dir / "short.nii") && Catch::Contains("truncated file") &&
                                   Catch::Contains("needs 24 bytes, only 19 present"));
  write_file(dir / "tiny.nii", Bytes(full.begin(), full.begin() + 100));
  CHECK_THAT(err("tiny.nii"), Catch::Contains("the NIfTI-1 header needs 348 bytes, only 100 present"));
  write_gzip(dir / "whole.nii.gz", full);
  Bytes gz = read_file(dir / "whole.nii.gz");
  write_file(dir / "cut.nii.gz", Bytes(gz.begin(), gz.begin() + gz.size() / 2));
  CHECK_THAT(err("cut.nii.gz"), Catch::Contains(dir / "cut.nii.gz") && Catch::Contains("truncated gzip stream"));
  // Corrupt stream: damage the deflate data (after the 10-byte gzip header).
  Bytes bad = gz;
  for (std::size_t i = 12; i < bad.size() - 8; ++i) bad[i] ^= 0x5a;
  write_file(dir / "bad.nii.gz", bad);
  CHECK_THAT(err("bad.nii.gz"), Catch::Contains(dir / "bad.nii.gz") && Catch::Contains("gzip stream"));
  // Corrupt CRC in the trailer: only the final check can notice.
  bad = gz;
  bad[bad.size() - 6] ^= 0xff;
  write_file(dir / "crc.nii.gz", bad);
  CHECK_THAT(err("crc.nii.gz"), Catch::Contains("corrupt gzip stream") && Catch::Contains("incorrect data check"));

  // Not NIfTI at all.
  write_file(dir / "text.nii", Bytes(400, 'x'));
  CHECK_THAT(err("text.nii"), Catch::Contains("not a NIfTI-1 file"));

  // Dimensions.
  spec.dims = {0, 3, 4};
  write_file(dir / "zero.nii", nifti_bytes(spec, u8));
  CHECK_THAT(err("zero.nii"), Catch::Contains(dir / "zero.nii") && Catch::Contains("not all positive"));
  spec.dims = {5000, 3, 4};
  write_file(dir / "huge.nii", nifti_bytes(spec, u8));
  CHECK_THAT(err("huge.nii"), Catch::Contains("5000×3×4 exceed the limit of 4096 per axis"));
  spec.dims = {4000, 4000, 200};
  write_file(dir / "many.nii", nifti_bytes(spec, u8));
  CHECK_THAT(err("many.nii"), Catch::Contains("more than the limit of 2^31"));
  spec.dims = {2, 3, 4, 2};
  write_file(dir / "4d.nii", nifti_bytes(spec, u8));
  CHECK_THAT(err("4d.nii"), Catch::Contains("dim[4] = 2; only one 3D volume"));
  // Header promises more voxels than the file holds.
  spec.dims = {200, 200, 200};
  write_file(dir / "lies.nii", nifti_bytes(spec, u8));
  CHECK_THAT(err("lies.nii"), Catch::Contains("needs 8000000 bytes, only 24 present"));

  // Unsupported voxel types.
  spec = NiftiSpec{};
  spec.datatype = DT_COMPLEX64;
  spec.bitpix = 64;
  write_file(dir / "complex.nii", nifti_bytes(spec, Bytes(24 * 8)));
  CHECK_THAT(err("complex.nii"), Catch::Contains("unsupported voxel type COMPLEX64"));
  spec.datatype = DT_RGB24;
  spec.bitpix = 24;
  write_file(dir / "rgb.nii", nifti_bytes(spec, Bytes(24 * 3)));
  CHECK_THAT(err("rgb.nii"), Catch::Contains("unsupported voxel type RGB24"));

  // An unknown datatype: our one line, nothing from niftilib on stderr (checked by the CLI test).
  spec.datatype = 12345;
  spec.bitpix = 8;
  write_file(dir / "unknown.nii", nifti_bytes(spec, u8));
  CHECK_THAT(err("unknown.nii"), Catch::Contains("unsupported voxel type unknown (code 12345)"));
  // bitpix that does not match the datatype.
  spec = NiftiSpec{};
  spec.bitpix = 16;
  write_file(dir / "bitpix.nii", nifti_bytes(spec, u8));
  CHECK_THAT(err("bitpix.nii"), Catch::Contains("bitpix 16 does not match the voxel type UINT8 (8 bits)"));
  // Non-finite scaling, whatever niftilib would make of it.
  spec = NiftiSpec{};
  spec.slope = std::numeric_limits<float>::quiet_NaN();
  write_file(dir / "nanslope.nii", nifti_bytes(spec, u8));
  CHECK_THAT(err("nanslope.nii"), Catch::Contains("scl_slope/scl_inter are not finite"));
  spec.slope = std::numeric_limits<float>::infinity();
  write_file(dir / "infslope.nii", nifti_bytes(spec, u8));
  CHECK_THAT(err("infslope.nii"), Catch::Contains("scl_slope/scl_inter are not finite"));
  // vox_offset beyond any file, before the header's end, or between bytes.
  spec = NiftiSpec{};
  for (auto [offset, message] : {std::pair{1e12f, "is not a whole number of bytes below 2^31"},
                                 std::pair{1e30f, "is not a whole number of bytes below 2^31"},
                                 std::pair{-1000.0f, "lies inside the 348-byte header"},
                                 std::pair{352.5f, "is not a whole number of bytes below 2^31"}}) {
    Bytes bytes = nifti_bytes(spec, u8);
    std::memcpy(bytes.data() + offsetof(nifti_1_header, vox_offset), &offset, sizeof offset);
    write_file(dir / "offset.nii", bytes);
    INFO(offset);
    CHECK_THAT(err("offset.nii"), Catch::Contains(message));
  }

  // Anisotropic voxels.
  spec = NiftiSpec{};
  spec.pixdim[2] = 2.5f;
  write_file(dir / "aniso.nii", nifti_bytes(spec, u8));
  CHECK_THAT(err("aniso.nii"), Catch::Contains("anisotropic voxels (pixdim 1.5, 1.5, 2.5)"));
  spec.pixdim[2] = 0.0f;
  write_file(dir / "flat.nii", nifti_bytes(spec, u8));
  CHECK_THAT(err("flat.nii"), Catch::Contains("is not positive and finite"));

  // NaN and infinite voxels (float32), also when scaling produces them.
  spec = NiftiSpec{};
  spec.datatype = DT_FLOAT32;
  spec.bitpix = 32;
  std::vector<float> f(24, 1.0f);
  f[13] = std::numeric_limits<float>::quiet_NaN();
  write_file(dir / "nan.nii", nifti_bytes(spec, as_bytes(f)));
  CHECK_THAT(err("nan.nii"), Catch::Contains("sample 13 (x 1, y 0, z 2) is NaN"));
  f[13] = 3e38f;
  spec.slope = 10.0f;
  write_file(dir / "overflow.nii", nifti_bytes(spec, as_bytes(f)));
  CHECK_THAT(err("overflow.nii"), Catch::Contains("sample 13 (x 1, y 0, z 2) is infinite"));

  // Unknown extension.
  CHECK_THAT(err("volume.vtk"), Catch::Contains("unknown file type"));
}

TEST_CASE("Colin27 (mricron-data ch2.nii.gz)", "[volume_io]") {
  const std::string path = "/usr/share/mricron/templates/ch2.nii.gz";
  Volume v = read_volume(path);
  CHECK(v.lattice == Lattice::cc);
  CHECK(v.dims == std::array<int, 3>{181, 217, 181});
  CHECK(v.spacing == 1.0);
  REQUIRE(v.samples.size() == 7109137u);
  // Reference figures from the decompressed file itself (uint8, slope 1, intercept 0).
  double sum = 0;
  float lo = 1e9f, hi = -1e9f;
  for (float x : v.samples) {
    sum += x;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  CHECK(sum == 317151210.0);
  CHECK(lo == 0.0f);
  CHECK(hi == 254.0f);
  CHECK(v.samples[v.index(0, 90, 108, 90)] == 33.0f);
  CHECK(v.samples[v.index(0, 100, 120, 80)] == 97.0f);
}

TEST_CASE("NRRD: BCC and CC round trips, bit for bit", "[volume_io]") {
  ScratchDir dir;
  for (Lattice lattice : {Lattice::bcc, Lattice::cc}) {
    Volume v = random_volume(lattice, {5, 3, 4}, lattice == Lattice::bcc ? 1u : 2u);
    std::string path = dir / (lattice == Lattice::bcc ? "bcc.nrrd" : "cc.NRRD");
    write_volume(v, path);
    require_identical(read_volume(path), v);
  }
  // A sampled BCC volume keeps its sub-lattice order: sub-lattice 1 is the slowest axis.
  Volume s = Volume::sample(Lattice::bcc, {2, 2, 2}, 0.5, {-1, -1, -1},
                            [](double x, double y, double z) { return x + 10 * y + 100 * z; });
  write_volume(s, dir / "s.nrrd");
  Volume r = read_volume(dir / "s.nrrd");
  CHECK(r.samples[r.index(1, 1, 0, 1)] == static_cast<float>(-0.25 + 10 * -0.75 + 100 * -0.25));
  require_identical(r, s);
}

TEST_CASE("NRRD: header layout", "[volume_io]") {
  ScratchDir dir;
  Volume v = Volume::sample(Lattice::bcc, {3, 2, 1}, 0.25, {1, 2, 3}, [](double, double, double) { return 1.5; });
  write_volume(v, dir / "v.nrrd");
  Bytes bytes = read_file(dir / "v.nrrd");
  std::string file(bytes.begin(), bytes.end());
  std::size_t end = file.find("\n\n");
  REQUIRE(end != std::string::npos);
  std::string header = file.substr(0, end + 2);
  CHECK_THAT(header, Catch::StartsWith("NRRD000"));
  CHECK_THAT(header, Catch::Contains("\ntype: float\n"));
  CHECK_THAT(header, Catch::Contains("\ndimension: 4\n"));
  CHECK_THAT(header, Catch::Contains("\nsizes: 3 2 1 2\n"));
  CHECK_THAT(header, Catch::Contains("\nspace directions: (0.25,0,0) (0,0.25,0) (0,0,0.25) none\n"));
  CHECK_THAT(header, Catch::Contains("\nkinds: space space space list\n"));
  CHECK_THAT(header, Catch::Contains("\nendian: little\n"));
  CHECK_THAT(header, Catch::Contains("\nencoding: raw\n"));
  CHECK_THAT(header, Catch::Contains("\nspace origin: (1,2,3)\n"));
  CHECK_THAT(header, Catch::Contains("\nbccspline_lattice:=bcc\n"));
  CHECK_THAT(header, Catch::Contains("\nbccspline_spacing:=0.25\n"));
  CHECK_THAT(header, Catch::Contains("\nbccspline_origin:=1 2 3\n"));
  // The data follow the header directly: 12 floats of 1.5, little-endian.
  REQUIRE(bytes.size() == header.size() + 12 * 4);
  std::vector<float> data(12);
  std::memcpy(data.data(), bytes.data() + header.size(), 48);
  CHECK(data == std::vector<float>(12, 1.5f));
}

TEST_CASE("NRRD: bad input", "[volume_io]") {
  ScratchDir dir;
  auto err = [&](const std::string& name) { return error_of([&] { read_volume(dir / name); }); };
  auto text_file = [&](const std::string& name, const std::string& text) {
    write_file(dir / name, Bytes(text.begin(), text.end()));
  };
  const std::string data(16, '\0');  // four float zeros
  text_file("nokeys.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 1\nencoding: raw\nendian: little\n\n" + data);
  CHECK_THAT(err("nokeys.nrrd"), Catch::Contains(dir / "nokeys.nrrd") && Catch::Contains("lacks the key/value pairs"));
  const std::string keys = "bccspline_lattice:=cc\nbccspline_spacing:=1\nbccspline_origin:=0 0 0\n";
  text_file("ok.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 1\nencoding: raw\nendian: little\n" + keys +
                           "\n" + data);
  CHECK(read_volume(dir / "ok.nrrd").samples == std::vector<float>(4, 0.0f));
  text_file("short.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 1\nencoding: raw\nendian: little\n" +
                              keys + "\n" + data.substr(0, 10));
  CHECK_THAT(err("short.nrrd"), Catch::Contains(dir / "short.nrrd"));
  text_file("lies.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 400 400 400\nencoding: raw\nendian: little\n" +
                             keys + "\n" + data);
  CHECK_THAT(err("lies.nrrd"), Catch::Contains("truncated: the header announces 256000000 bytes of data"));
  text_file("huge.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 5000 1 1\nencoding: raw\nendian: little\n" +
                             keys + "\n" + data);
  CHECK_THAT(err("huge.nrrd"), Catch::Contains("exceed the limit of 4096 per axis"));
  text_file("short.nrrd", "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 1\nencoding: raw\nendian: little\n" + keys +
                              "\n" + data);
  CHECK_THAT(err("short.nrrd"), Catch::Contains("unsupported NRRD type 'short'"));
  text_file("gz.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 1\nencoding: gzip\nendian: little\n" + keys +
                           "\n" + data);
  CHECK_THAT(err("gz.nrrd"), Catch::Contains("unsupported NRRD encoding 'gzip'"));
  text_file("lattice.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 1\nencoding: raw\nendian: little\n"
                            "bccspline_lattice:=bcc\nbccspline_spacing:=1\nbccspline_origin:=0 0 0\n\n" + data);
  CHECK_THAT(err("lattice.nrrd"), Catch::Contains("a bcc volume needs dimension 4, the header has 3"));
  text_file("spacing.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 1\nencoding: raw\nendian: little\n"
                            "bccspline_lattice:=cc\nbccspline_spacing:=-2\nbccspline_origin:=0 0 0\n\n" + data);
  CHECK_THAT(err("spacing.nrrd"), Catch::Contains("bccspline_spacing is '-2'"));
  text_file("nan.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 1\nencoding: raw\nendian: little\n" + keys +
                            "\n" + std::string(12, '\0') + std::string("\x00\x00\xc0\x7f", 4));
  CHECK_THAT(err("nan.nrrd"), Catch::Contains("sample 3 (x 1, y 1, z 0) is NaN"));
  text_file("garbage.nrrd", "hello\n");
  CHECK_THAT(err("garbage.nrrd"), Catch::Contains("not an NRRD file"));
  text_file("numbers.nrrd", "1 2 3\n4 5 6\n");  // teem would read this as a plain-text array
  CHECK_THAT(err("numbers.nrrd"), Catch::Contains("not an NRRD file"));
  text_file("badfield.nrrd", "NRRD0004\ntype: float\ndimension: three\n\n");
  CHECK_THAT(err("badfield.nrrd"), Catch::Contains("not a readable NRRD header") && Catch::Contains("dimension"));
  CHECK_THAT(err("missing.nrrd"), Catch::Contains("No such file"));
}

TEST_CASE("write_volume: atomic, nothing left behind on failure", "[volume_io]") {
  ScratchDir dir;
  Volume v = random_volume(Lattice::bcc, {4, 4, 4}, 3);

  // Replacing an existing file: the new content, no temporary file beside it.
  write_file(dir / "out.nrrd", Bytes(10, 'x'));
  write_volume(v, dir / "out.nrrd");
  require_identical(read_volume(dir / "out.nrrd"), v);
  CHECK(dir.entries() == std::vector<std::string>{"out.nrrd"});

  // Target is a folder: the rename fails, the temporary file is removed.
  REQUIRE(::mkdir((dir / "sub.nrrd").c_str(), 0755) == 0);
  CHECK_THROWS_MATCHES(write_volume(v, dir / "sub.nrrd"), FileError, testing::Says(Catch::Contains(dir / "sub.nrrd") && Catch::Contains("renaming the temporary file")));
  std::vector<std::string> names = dir.entries();
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"out.nrrd", "sub.nrrd"});
  ::rmdir((dir / "sub.nrrd").c_str());

  // Missing folder.
  CHECK_THROWS_MATCHES(write_volume(v, dir / "no/such/folder.nrrd"), FileError, testing::Says(Catch::Contains("cannot create a temporary file in") && Catch::Contains("No such file")));

  // Volumes that would not read back are refused before any file is created.
  Volume nan = v;
  nan.samples[70] = std::numeric_limits<float>::quiet_NaN();
  // Only NRRD is written: any other name is refused before anything is written.
  for (const char* name : {"x.nii.gz", "x.nii", "x.png", "x", "x.nhdr", "nrrd"}) {
    INFO(name);
    CHECK_THROWS_MATCHES(write_volume(v, dir / name), InvalidArgument,
                         testing::Says(Catch::Contains("must end in .nrrd")));
    CHECK_FALSE(std::ifstream(dir / name).good());
  }
  CHECK_THROWS_MATCHES(write_volume(nan, dir / "nan.nrrd"), FileError, testing::Says(Catch::Contains("sample 70 (x 2, y 1, z 0, sub-lattice 1) is NaN")));
  Volume broken = v;
  broken.samples.pop_back();
  CHECK_THROWS_MATCHES(write_volume(broken, dir / "broken.nrrd"), FileError, testing::Says(Catch::Contains("cannot write: volume holds 127 samples")));
  CHECK(dir.entries() == std::vector<std::string>{"out.nrrd"});
}

namespace {

// The figures of summarize_volume, from a whole volume: min, max, and the mean summed in double
// in storage order.
void require_summary_of(const VolumeSummary& s, const Volume& v) {
  REQUIRE(s.lattice == v.lattice);
  REQUIRE(s.dims == v.dims);
  REQUIRE(s.spacing == v.spacing);
  REQUIRE(s.origin == v.origin);
  REQUIRE(s.samples == v.size());
  double lo = v.samples[0], hi = v.samples[0], sum = 0.0;
  for (float x : v.samples) {
    lo = std::min<double>(lo, x);
    hi = std::max<double>(hi, x);
    sum += x;
  }
  CHECK(s.min == lo);
  CHECK(s.max == hi);
  CHECK(s.mean == sum / static_cast<double>(v.size()));
}

}  // namespace

// The readers hand on their samples in pieces of 2^20: volumes of a little more than one piece,
// in every format, read whole and summarized, cross the pieces' boundaries.
TEST_CASE("volume files larger than one piece: read and summarized alike", "[volume_io]") {
  ScratchDir dir;
  SECTION("NRRD") {
    Volume v = random_volume(Lattice::bcc, {80, 90, 75}, 4);  // 1 080 000 samples
    write_volume(v, dir / "v.nrrd");
    require_identical(read_volume(dir / "v.nrrd"), v);
    require_summary_of(summarize_volume(dir / "v.nrrd"), v);
    // A NaN in the second piece is found there, with its index.
    v.samples[(std::size_t(1) << 20) + 5] = std::nanf("");
    std::string path = dir / "nan.nrrd";
    {
      // write_volume refuses NaN: patch a copy of the file instead (the data end it).
      Bytes bytes = read_file(dir / "v.nrrd");
      std::size_t at = bytes.size() - (v.size() - ((std::size_t(1) << 20) + 5)) * 4;
      std::memcpy(bytes.data() + at, &v.samples[(std::size_t(1) << 20) + 5], 4);
      write_file(path, bytes);
    }
    CHECK_THAT(error_of([&] { summarize_volume(path); }), Catch::Matchers::Contains("sample 1048581 ") &&
                                                                Catch::Matchers::Contains("is NaN"));
    CHECK_THAT(error_of([&] { read_volume(path); }), Catch::Matchers::Contains("sample 1048581 "));
  }
  SECTION("NIfTI, big-endian int16, scaled, plain and gzip") {
    NiftiSpec spec;
    spec.datatype = DT_INT16;
    spec.bitpix = 16;
    spec.dims = {128, 128, 70};  // 1 146 880 voxels
    spec.slope = 0.5f;
    spec.inter = -3.0f;
    spec.big_endian = true;
    std::vector<std::int16_t> values(128 * 128 * 70);
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<std::int16_t>((i * 7919) % 65536 - 32768);
    Bytes file = nifti_bytes(spec, as_bytes(values, true));
    write_file(dir / "v.nii", file);
    write_gzip(dir / "v.nii.gz", file);
    for (const char* name : {"v.nii", "v.nii.gz"}) {
      Volume v = read_volume(dir / name);
      REQUIRE(v.size() == values.size());
      for (std::size_t i : {std::size_t(0), std::size_t(1) << 20, values.size() - 1})
        CHECK(v.samples[i] == static_cast<float>(values[i] * 0.5 - 3.0));
      require_summary_of(summarize_volume(dir / name), v);
    }
  }
  SECTION("raw float32 and uint8") {
    Volume v = random_volume(Lattice::cc, {128, 100, 90}, 5);  // 1 152 000 samples
    write_file(dir / "v.raw", as_bytes(v.samples));
    RawFormat format;
    format.dims = v.dims;
    format.type = VoxelType::float32;
    Volume r = read_raw(dir / "v.raw", format);
    REQUIRE(std::memcmp(r.samples.data(), v.samples.data(), v.size() * 4) == 0);
    r.spacing = v.spacing;  // the raw file carries neither spacing nor origin
    r.origin = v.origin;
    VolumeSummary s = summarize_raw(dir / "v.raw", format);
    s.spacing = v.spacing;
    s.origin = v.origin;
    require_summary_of(s, r);
    format.type = VoxelType::uint8;
    format.dims = {128, 100, 360};
    require_summary_of(summarize_raw(dir / "v.raw", format), read_raw(dir / "v.raw", format));
  }
}
