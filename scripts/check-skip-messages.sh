#!/usr/bin/env bash
# Fails when a test source under tests/ prints a skip message that does not start with
# `skipped: ` (docs/reliability.md, "Skipped tests"). ctest reports a test as skipped by matching
# that prefix (SKIP_REGULAR_EXPRESSION "skipped: " for Catch2, the scripts' output for exit code 77),
# so any other wording ("skipped the ...", "Skipping ...") would pass silently instead.
#
# A message is a string literal on a line that prints (WARN, INFO, FAIL, SUCCEED, message, echo,
# printf, puts, cout, cerr, ...) or on a line that starts with a string literal (the continuation of
# a message split over lines). Each such literal that mentions "skip" (any case) must begin with
# `skipped: `. Comment lines are not messages. tests/data/ (reference data and its generators) is
# not scanned.
# Usage: scripts/check-skip-messages.sh [DIR...]   (default: the repository's tests/)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dirs=("$@")
((${#dirs[@]})) || dirs=("$root/tests")

mapfile -d '' files < <(find "${dirs[@]}" -path '*/data' -prune -o -type f \
  \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.cmake' -o -name 'CMakeLists.txt' \
     -o -name '*.sh' -o -name '*.py' \) -print0 | sort -z)
if ((${#files[@]} == 0)); then
  echo "check-skip-messages: no test sources under ${dirs[*]}" >&2
  exit 1
fi

# perl prints FILE:LINE: TEXT for each offending line and exits 1 if there was any.
perl -ne '
  BEGIN { $bad = 0 }
  my $line = $_;
  chomp $line;
  next if $line =~ m{^\s*(//|#|/\*|\*)};
  my $prints = $line =~ m{\b(WARN|INFO|UNSCOPED_INFO|CAPTURE|FAIL|FAIL_CHECK|SUCCEED|message|echo|printf|fprintf|puts|cout|cerr|clog|print)\b};
  my $continues = $line =~ m{^\s*(<<\s*)?["\x27]};
  if ($prints || $continues) {
    my @literals;
    my $rest = $line;
    while ($rest =~ s{"((?:[^"\\]|\\.)*)"}{ }) {
      my $d = $1;  # a shell command in a CMake string (sh -c "echo \x27...\x27"): its quoted words
      my @inner = $d =~ m{\x27([^\x27]*)\x27}g;
      push @literals, (@inner ? @inner : $d);
    }
    while ($rest =~ s{\x27([^\x27]*)\x27}{ }) { push @literals, $1; }
    for my $s (@literals) {
      if ($s =~ /skip/i && $s !~ /^skipped: /) {
        print "$ARGV:$.: a skip message must start with \"skipped: \": $line\n";
        $bad = 1;
        last;
      }
    }
  }
  close ARGV if eof;  # $. counts lines per file
  END { exit $bad }
' "${files[@]}" || {
  echo "check-skip-messages: the lines above print a skip message without the \"skipped: \" prefix" >&2
  exit 1
}
echo "check-skip-messages: ${#files[@]} test sources, every skip message starts with \"skipped: \""
