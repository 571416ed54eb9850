#!/bin/sh
# grammar.sh: grammar/nsc.ebnf, the rule comments in the parser, the lexer's keywords and the
# man page say the same thing:
#  1. every quoted word of the grammar is a keyword of the lexer, and every keyword is in the
#     grammar;
#  2. every rule written above a parse function stands, word for word, in the grammar;
#  3. every keyword is documented in man/nullray.1.
set -u
g="$top_srcdir/grammar/nsc.ebnf"
man="$top_srcdir/man/nullray.1"
fail=0
keywords=$("$NULLRAY" --list-keywords) || { echo "nullray --list-keywords failed"; exit 1; }
[ -n "$keywords" ] || { echo "no keywords listed"; exit 1; }

# Rule statements, one per line with blanks collapsed: a statement starts at "name ->" and
# runs until the next one or the end of its comment block.
statements() { # $1 = src|ebnf, files...
    mode=$1; shift
    awk -v mode="$mode" '
        function flush() { if (cur != "") { gsub(/[ \t]+/, " ", cur); sub(/^ /, "", cur); sub(/ $/, "", cur); print cur }; cur = "" }
        mode == "src" {
            if ($0 ~ /^\/\* [a-z_][a-z_0-9]* -> /) { inrule = 1 }
            if (!inrule) next
            line = $0; ended = (line ~ /\*\//)
            sub(/ *\*\/.*$/, "", line); sub(/^\/\* /, "", line); sub(/^ \* ?/, "", line)
            if (line ~ /^[a-z_][a-z_0-9]* -> /) flush()
            cur = cur " " line
            if (ended) { flush(); inrule = 0 }
            next
        }
        mode == "ebnf" {
            if ($0 ~ /^\(\*/) incomment = 1
            if (incomment) { if ($0 ~ /\*\)/) incomment = 0; flush(); next }
            if ($0 ~ /^[a-z_][a-z_0-9]* -> /) { flush(); cur = $0; next }
            if ($0 ~ /^[ \t]+[^ \t]/ && cur != "") { cur = cur " " $0; next }
            flush()
        }
        END { flush() }' "$@"
}
words=$(statements ebnf "$g" | grep -o "'#\{0,1\}[a-z_][a-z_0-9]*'" | tr -d "'#" | sort -u)
for w in $words; do
    printf '%s\n' "$keywords" | grep -qx "$w" || { echo "grammar word '$w' is not a keyword"; fail=1; }
done
for w in $keywords; do
    printf '%s\n' "$words" | grep -qx "$w" || { echo "keyword '$w' is missing from the grammar"; fail=1; }
done

gram=$(statements ebnf "$g")
n=0
rules=$(mktemp "${TMPDIR:-/tmp}/nullray-rules.XXXXXX") || exit 99
statements src "$top_srcdir"/src/parse*.c > "$rules"
while IFS= read -r rule; do
    n=$((n + 1))
    printf '%s\n' "$gram" | grep -Fqx -- "$rule" || { echo "rule not in grammar/nsc.ebnf as written in the parser: $rule"; fail=1; }
done < "$rules"
rm -f "$rules"
[ "$n" -ge 30 ] || { echo "only $n rule comments found in the parser"; fail=1; }

for w in $keywords; do
    grep -qw -- "$w" "$man" || { echo "keyword '$w' is not documented in man/nullray.1"; fail=1; }
done
[ $fail -eq 0 ] && echo "grammar, parser ($n rules), lexer and man page agree"
exit $fail
