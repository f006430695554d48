#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "support.hpp"
#include "core/cache_directory.hpp"
#include "table/table_cache.hpp"

using namespace bccspline;
using bccspline::testing::context;
namespace fs = std::filesystem;

namespace {

// The cache folder of these tests, with the table file of a filter in it.
class TemporaryCache : public bccspline::testing::TemporaryCacheFolder {
 public:
  fs::path file(const std::string& filter, TableMethod method, int resolution) const {
    return detail::table_cache_file(dir(), Filter::parse(filter), method, resolution, version());
  }
};

bool same_bits(const KernelTable& a, const KernelTable& b) {
  return a.values.size() == b.values.size() &&
         std::memcmp(a.values.data(), b.values.data(), a.values.size() * sizeof(float)) == 0;
}

void flip_byte(const fs::path& file, std::size_t from_end) {
  std::fstream f(file, std::ios::binary | std::ios::in | std::ios::out);
  f.seekg(-static_cast<std::streamoff>(from_end), std::ios::end);
  char c = 0;
  f.read(&c, 1);
  f.seekp(-static_cast<std::streamoff>(from_end), std::ios::end);
  c = static_cast<char>(c ^ 0x10);
  f.write(&c, 1);
}

}  // namespace

TEST_CASE("a warm table load equals the cold table bit for bit", "[cache]") {
  TemporaryCache cache;
  for (const char* name : {"bcc3", "box-linear"}) {
    INFO(name);
    Filter f = Filter::parse(name);
    TableOptions options{32, TableMethod::automatic};
    KernelTable cold = tabulate(context(), f, options);
    CHECK_FALSE(cold.from_cache);
    CHECK(fs::exists(cache.file(name, cold.method, 32)));
    KernelTable warm = tabulate(context(), f, options);
    CHECK(warm.from_cache);
    CHECK(warm.method == cold.method);
    CHECK(warm.layout.resolution() == cold.layout.resolution());
    CHECK(warm.layout.half_width() == cold.layout.half_width());
    CHECK(same_bits(warm, cold));
  }
  // Every file was renamed into place: no temporary is left behind.
  CHECK(cache.files() == 2);
}

TEST_CASE("the table cache keys by resolution and method", "[cache]") {
  TemporaryCache cache;
  Filter f = Filter::parse("bcc1");
  KernelTable exact = tabulate(context(), f, {32, TableMethod::exact});
  KernelTable fft = tabulate(context(), f, {32, TableMethod::fft});
  KernelTable larger = tabulate(context(), f, {48, TableMethod::exact});
  CHECK_FALSE(fft.from_cache);
  CHECK_FALSE(larger.from_cache);
  CHECK(cache.files() == 3);
  CHECK(tabulate(context(), f, {32, TableMethod::fft}).from_cache);
}

TEST_CASE("a corrupt cache file is rejected and rewritten", "[cache]") {
  TemporaryCache cache;
  Filter f = Filter::parse("bcc2");
  TableOptions options{32, TableMethod::fft};
  KernelTable cold = tabulate(context(), f, options);
  fs::path file = cache.file("bcc2", TableMethod::fft, 32);
  REQUIRE(fs::exists(file));

  SECTION("a flipped bit in the values") { flip_byte(file, 1000); }
  SECTION("a flipped bit in the checksum") { flip_byte(file, 1); }
  SECTION("a truncated file") { fs::resize_file(file, fs::file_size(file) / 2); }
  SECTION("an empty file") { fs::resize_file(file, 0); }

  CHECK_FALSE(detail::read_cached_table(file, f, TableMethod::fft, cold.layout, version()));
  KernelTable again = tabulate(context(), f, options);
  CHECK_FALSE(again.from_cache);
  CHECK(same_bits(again, cold));
  // The fresh table replaced the broken file.
  KernelTable warm = tabulate(context(), f, options);
  CHECK(warm.from_cache);
  CHECK(same_bits(warm, cold));
}

TEST_CASE("a folder where a cached table should be is ignored", "[cache]") {
  TemporaryCache cache;
  Filter f = Filter::parse("bcc1");
  const fs::path file = cache.file("bcc1", TableMethod::exact, 32);
  fs::create_directories(file);
  CHECK_FALSE(detail::read_cached_table(file, f, TableMethod::exact, TableLayout(32, f.half_width()), version()));
  // The table is made as without a cache; the folder stays (a rename cannot replace it).
  KernelTable table = tabulate(context(), f, {32, TableMethod::exact});
  CHECK_FALSE(table.from_cache);
  CHECK(table.values.size() == table.layout.size());
  CHECK(fs::is_directory(file));
}

TEST_CASE("a cache file of another key or version is ignored", "[cache]") {
  TemporaryCache cache;
  Filter bcc2 = Filter::parse("bcc2"), bcc3 = Filter::parse("bcc3");
  KernelTable t3 = tabulate(context(), bcc3, {32, TableMethod::fft});
  KernelTable t2 = tabulate(context(), bcc2, {32, TableMethod::fft, false});

  SECTION("another filter's file under this filter's name") {
    // The file is intact, but its header names bcc3.
    fs::copy_file(cache.file("bcc3", TableMethod::fft, 32), cache.file("bcc2", TableMethod::fft, 32));
    CHECK_FALSE(detail::read_cached_table(cache.file("bcc2", TableMethod::fft, 32), bcc2, TableMethod::fft,
                                          t2.layout, version()));
    KernelTable loaded = tabulate(context(), bcc2, {32, TableMethod::fft});
    CHECK_FALSE(loaded.from_cache);
    CHECK(same_bits(loaded, t2));
  }
  SECTION("another library version") {
    fs::path file = cache.file("bcc3", TableMethod::fft, 32);
    REQUIRE(detail::write_cached_table(file, t3, "0.0.0-other"));
    CHECK_FALSE(detail::read_cached_table(file, bcc3, TableMethod::fft, t3.layout, version()));
    CHECK(detail::read_cached_table(file, bcc3, TableMethod::fft, t3.layout, "0.0.0-other"));
    CHECK_FALSE(tabulate(context(), bcc3, {32, TableMethod::fft}).from_cache);
  }
  SECTION("another method") {
    fs::path file = cache.file("bcc3", TableMethod::fft, 32);
    CHECK_FALSE(detail::read_cached_table(file, bcc3, TableMethod::exact, t3.layout, version()));
  }
  SECTION("another resolution") {
    fs::path file = cache.file("bcc3", TableMethod::fft, 32);
    CHECK_FALSE(detail::read_cached_table(file, bcc3, TableMethod::fft, TableLayout(48, bcc3.half_width()),
                                          version()));
  }
}

TEST_CASE("the table cache can be bypassed or switched off", "[cache]") {
  TemporaryCache cache;
  Filter f = Filter::parse("cc1");
  CHECK_FALSE(tabulate(context(), f, {32, TableMethod::automatic, false}).from_cache);
  CHECK(cache.files() == 0);
  setenv("BCCSPLINE_CACHE_DIR", "off", 1);
  CHECK_FALSE(detail::cache_directory());
  tabulate(context(), f, {32, TableMethod::automatic});
  CHECK_FALSE(tabulate(context(), f, {32, TableMethod::automatic}).from_cache);
  CHECK(cache.files() == 0);
}

TEST_CASE("the table cache folder follows the environment", "[cache]") {
  TemporaryCache cache;
  CHECK(detail::cache_directory() == cache.dir());
  unsetenv("BCCSPLINE_CACHE_DIR");
  std::string saved_xdg = std::getenv("XDG_CACHE_HOME") ? std::getenv("XDG_CACHE_HOME") : "";
  setenv("XDG_CACHE_HOME", "/some/where", 1);
  CHECK(detail::cache_directory() == fs::path("/some/where/bccspline"));
  unsetenv("XDG_CACHE_HOME");
  if (const char* home = std::getenv("HOME"))
    CHECK(detail::cache_directory() == fs::path(home) / ".cache" / "bccspline");
  if (!saved_xdg.empty()) setenv("XDG_CACHE_HOME", saved_xdg.c_str(), 1);
}
