# Reads back the commands and options that the program's help prints from their declarations
# (host/usage.cpp), for the tests of the options to source. Each function reads a help text on
# stdin: `bccspline --help` for commands_of, `bccspline <command> --help` for the others.

# The commands of the overview, one a line.
commands_of() {
  sed -n '/^commands:/,/^$/p' | grep -E '^  [a-z]' | awk '{print $1}' | sort -u
}

# The options a command declares, one a line: "--name" for a flag, "--name VALUE" for an option
# that takes a value. They are the lines under the headings "options:", "raw options:", …,
# "common options:" that start with two blanks and a dash; the label ends at two blanks (or at
# the line's end, where the help starts on the next line), and "-o, " is a short name.
declared_options() {
  awk '
    /^$/ { listing = 0; next }
    /^([a-z]+ )?options:$/ { listing = 1; next }
    listing && /^  -/ {
      label = substr($0, 3)
      cut = index(label, "  ")
      if (cut) label = substr(label, 1, cut - 1)
      sub(/^-[a-zA-Z], /, "", label)
      print label
    }'
}

# The options the forms of a command (its usage lines) name, one a line.
synopsis_options() {
  sed -n '/^usage:$/,/^$/p' | grep -o -- '--[a-z][a-z0-9-]*' | sort -u
}
