#!/usr/bin/env bash
# CLI test: the same failure gives the same exit code in every command. An --out that
# cannot be created is an input error (2); an output file that cannot be written is a
# failed run (1), and the message names the file.
# Arguments: path of the leapflap binary, source dir, work dir.
. "$(dirname "$0")/testlib.bash" "$@"
INI=$SRC/examples/paper.ini
WING=$SRC/examples/wing.ini
touch afile
# command, the first file it writes, its arguments
cases=(
    "leap|leap.csv|--config $INI"
    "fly|fly.csv|--config $INI --set flight.t_end_s=0.2"
    "aero|aero.csv|--config $WING"
    "export|leapflap_leap.xml|mjcf --config $INI"
    "linkage|linkage.csv|--ground 35 --crank 30.08 --coupler 53.06 --rocker 48.15"
)
for c in "${cases[@]}"; do
    IFS='|' read -r cmd file args <<<"$c"
    # shellcheck disable=SC2086
    rc_is 2 "cannot create output directory afile/x" "$CLI" $cmd $args --out afile/x --no-figures --quiet
    rm -rf o && mkdir -p "o/$file" # a directory where the file should go
    # shellcheck disable=SC2086
    rc_is 1 "o/$file" "$CLI" $cmd $args --out o --no-figures --quiet
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
