#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# SPDX-FileCopyrightText: 2026 the jointcal developers
# Function lengths of the project's sources (benchmark helper, not a test): the longest functions,
# and how many exceed 60 and 100 lines. Usage: tests/bench/function_lengths.sh [SOURCE_DIR] [N]
cd "${1:-.}" || exit 2
ctags -R --languages=C++ --c++-kinds=f --fields=+ne -o - forward inverse tests/*.cc tests/fuzz 2>/dev/null |
  awk -F'\t' '{ line = ""; end = ""; for (i = 4; i <= NF; ++i) { if ($i ~ /^line:/) line = substr($i, 6); if ($i ~ /^end:/) end = substr($i, 5) }
               if (line != "" && end != "") print end - line + 1, $2 ":" line, $1 }' |
  sort -rn > /tmp/function_lengths.$$
echo "functions: $(wc -l < /tmp/function_lengths.$$), over 60 lines: $(awk '$1 > 60' /tmp/function_lengths.$$ | wc -l), over 100 lines: $(awk '$1 > 100' /tmp/function_lengths.$$ | wc -l)"
head -n "${2:-15}" /tmp/function_lengths.$$
rm -f /tmp/function_lengths.$$
