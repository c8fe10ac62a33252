#!/usr/bin/env bash
# check_man_options.sh PROGRAM MANPAGE: every option that `PROGRAM --help` prints (a word
# starting with - or --) appears in the man page, so that the two cannot drift apart.
set -uo pipefail
program=$1 man=$2
help=$(QT_QPA_PLATFORM=offscreen "$program" --help 2>&1) || {
    echo "FAIL: $program --help exited with an error: $help"; exit 1; }
# The page as text: roff's \- is a hyphen; font changes \fB \fI \fR \fP go.
text=$(sed -e 's/\\-/-/g' -e 's/\\f[BIRP]//g' -e 's/\\(..//g' "$man")
mapfile -t options < <(printf '%s\n' "$help" |
    grep -oE '(^|[[:space:][|,(])--?[a-z][a-z0-9-]*' | sed -E 's/^[^-]*//' | sort -u)
[[ ${#options[@]} -ge 3 ]] || { echo "FAIL: found only ${#options[@]} options in $program --help"; exit 1; }
missing=()
for option in "${options[@]}"; do
    # A here-string, not a pipe: grep -q stops at the first match, and under pipefail the
    # writer's SIGPIPE would count as "missing".
    grep -qE -- "(^|[^a-z0-9-])${option}([^a-z0-9-]|$)" <<<"$text" || missing+=("$option")
done
if [[ ${#missing[@]} -gt 0 ]]; then
    echo "FAIL: $(basename "$man") lacks ${#missing[@]} option(s) that $(basename "$program") --help prints: ${missing[*]}"
    exit 1
fi
echo "$(basename "$man"): all ${#options[@]} options of --help present"
