#include "usage.hpp"

#include <algorithm>
#include <string>

#include "shared_options.hpp"

namespace bccspline::cli {
namespace {

// The usage text's lines hold at most this many characters (help is wrapped to fit).
constexpr std::size_t kWidth = 100;
// An option's help starts in one column for the whole --help, after the command's longest label
// but no further right than this: a longer label puts its help on the next line.
constexpr std::size_t kMaxLabel = 26;

const char* const kNames =
    "filters: bcc0 ... bcc5, box-linear, box-cubic, cc0 ... cc3\n"
    "signals: ml (Marschner-Lobb), gauss, sphere, linear\n";

// Characters, not bytes: the help holds UTF-8 ("…", "∇f̃").
std::size_t text_width(const std::string& s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

// "--name VALUE", or "-o, --output FILE" for an option with a short name.
std::string label(const Option& o) {
  std::string text = o.short_name ? std::string("-") + o.short_name + ", " : "";
  text += "--" + o.name;
  if (!o.is_flag()) text += " " + o.value;
  return text;
}

// Prints `text` from column `first` of a line that holds `used` characters so far, wrapped at
// blanks into lines of at most kWidth characters, each further line indented to `column`.
void print_wrapped(std::FILE* out, const std::string& text, std::size_t used, std::size_t first, std::size_t column) {
  std::string line(first > used ? first - used : 0, ' ');
  std::size_t width = std::max(used, first);
  bool first_word = true;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = std::min(text.find(' ', start), text.size());
    const std::string word = text.substr(start, end - start);
    start = end + 1;
    if (word.empty()) continue;
    // A word wider than a whole line stays on its own line, however long.
    if (!first_word && width + 1 + text_width(word) > kWidth) {
      std::fprintf(out, "%s\n", line.c_str());
      line.assign(column, ' ');
      width = column;
      first_word = true;
    }
    line += (first_word ? "" : " ") + word;
    width += (first_word ? 0 : 1) + text_width(word);
    first_word = false;
  }
  std::fprintf(out, "%s\n", line.c_str());
}

// The column where the help of `options` starts.
std::size_t help_column(const std::vector<Option>& options) {
  std::size_t longest = 0;
  for (const Option& o : options) longest = std::max(longest, text_width(label(o)));
  return 2 + std::min(longest, kMaxLabel) + 2;
}

// The same for every group of a command, so that its help lines up in one column.
std::size_t help_column(const std::vector<OptionGroup>& groups) {
  std::vector<Option> options;
  for (const OptionGroup& g : groups) options.insert(options.end(), g.options.begin(), g.options.end());
  return help_column(options);
}

void print_option(std::FILE* out, const Option& o, std::size_t column) {
  const std::string text = "  " + label(o);
  std::fputs(text.c_str(), out);
  std::size_t used = text_width(text);
  // The help two blanks after the label at least (what separates them when it is read back).
  if (used + 2 > column) {
    std::fputc('\n', out);
    used = 0;
  }
  print_wrapped(out, o.help, used, column, column);
}

void print_group(std::FILE* out, const OptionGroup& group, std::size_t column) {
  std::fprintf(out, "\n%s:\n", group.title.c_str());
  if (!group.note.empty()) print_wrapped(out, group.note, 0, 2, 2);
  for (const Option& o : group.options) print_option(out, o, column);
}

// Prints `text` with every line indented by `indent` spaces.
void print_indented(std::FILE* out, const std::string& text, int indent) {
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = std::min(text.find('\n', start), text.size());
    std::fprintf(out, "%*s%s\n", indent, "", text.substr(start, end - start).c_str());
    start = end + 1;
  }
}

bool takes(const Command& c, const std::string& option) {
  for (const OptionGroup& g : c.options)
    for (const Option& o : g.options)
      if (o.name == option) return true;
  return false;
}

}  // namespace

void print_overview(std::FILE* out, const std::vector<const Command*>& commands) {
  std::fputs("usage: bccspline <command> [options]   (bccspline <command> --help for one command)\n\ncommands:\n", out);
  for (const Command* c : commands) {
    print_indented(out, c->synopsis, 2);
    print_indented(out, c->summary, 6);
  }
  std::fputs("\ncommon options (each command's --help lists those it takes):\n", out);
  const std::vector<Option> common = all_common_options();
  const std::size_t column = help_column(common);
  for (const Option& o : common) {
    print_option(out, o, column);
    std::string users;
    for (const Command* c : commands)
      if (takes(*c, o.name)) users += (users.empty() ? "" : ", ") + c->name;
    print_wrapped(out, "taken by: " + users, 0, column, column);
  }
  std::fputc('\n', out);
  std::fputs(kNames, out);
}

void print_usage(std::FILE* out, const Command& c) {
  // Each form starts with the command's name and gets the program's; continuation lines are
  // shifted as far.
  std::string synopsis;
  for (std::size_t start = 0; start < c.synopsis.size();) {
    std::size_t end = std::min(c.synopsis.find('\n', start), c.synopsis.size());
    std::string line = c.synopsis.substr(start, end - start);
    synopsis += (line.compare(0, c.name.size(), c.name) == 0 ? "bccspline " : "          ") + line + "\n";
    start = end + 1;
  }
  std::fputs("usage:\n", out);
  print_indented(out, synopsis, 2);
  std::fputc('\n', out);
  print_indented(out, c.summary, 0);
  if (!c.notes.empty()) {
    std::fputc('\n', out);
    print_wrapped(out, c.notes, 0, 0, 0);
  }
  const std::size_t column = help_column(c.options);
  for (const OptionGroup& g : c.options)
    if (!g.options.empty()) print_group(out, g, column);
  std::fputc('\n', out);
  std::fputs(kNames, out);
}

}  // namespace bccspline::cli
