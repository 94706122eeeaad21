#!/usr/bin/env bash
# The man page and --help describe the same options: every option in `hillshadow --help` and
# in each subcommand's --help is documented in man/hillshadow.1, and every --option the man
# page documents exists in some --help.
# usage: man_matches_help.sh HILLSHADOW MAN_PAGE
set -euo pipefail
hs=$1 man=$2
commands=$("$hs" --help | awk '/^Subcommands:/{on=1; next} on && /^  [a-z]/{print $1}')
[ -n "$commands" ] || { echo "FAIL: no subcommands in --help"; exit 1; }
help_text=$("$hs" --help; for c in $commands; do "$hs" "$c" --help; done)
options=$(echo "$help_text" | grep -oE '(^|[ ,])--?[a-zA-Z][a-zA-Z0-9-]*' | sed 's/^[ ,]//' | sort -u)
man_text=$(sed 's/\\-/-/g' "$man")
fail=0
for c in $commands; do
  grep -q "^\.SS $c\$" "$man" || { echo "FAIL: subcommand '$c' has no section in the man page"; fail=1; }
done
for o in $options; do
  # Here-strings, not pipes: under pipefail `echo | grep -q` fails when grep exits early.
  grep -qE -- "(^|[^a-zA-Z0-9-])$o([^a-zA-Z0-9-]|$)" <<<"$man_text" || { echo "FAIL: $o is in --help but not in the man page"; fail=1; }
done
# Spellings the man page names only to say that they are not options (one meaning per spelling).
retired="--az --alt"
for o in $retired; do
  grep -qx -- "$o" <<<"$options" && { echo "FAIL: $o is in --help, but the man page says it is not an option"; fail=1; }
done
for o in $(grep -oE -- '--[a-z][a-z0-9-]*' <<<"$man_text" | sort -u); do
  grep -qxF -- "$o" <<<"${retired// /$'\n'}" && continue
  grep -qx -- "$o" <<<"$options" || { echo "FAIL: $o is in the man page but in no --help"; fail=1; }
done
[ $fail -eq 0 ] && echo "ok: $(echo "$options" | wc -l) options agree"
exit $fail
