#!/usr/bin/env bash
# tk-info / tk-dump command lines: header listing, CSV values re-derived from the formulas in
# make_sample_tkb.cpp (exact round trip of the shortest text), .npy loaded by NumPy, one-line errors with their
# exit status on missing / garbage / truncated files.  Usage: cli_tk_tools.sh BIN_DIR SHARE_DIR
set -u
bin=$1
info=$bin/tk-info
dump=$bin/tk-dump
py=/usr/bin/python3   # Debian's python3 has numpy; the first python3 on PATH may not
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

"$bin/make_sample_tkb" "$tmp/s.tkb" || { echo "FAIL: make_sample_tkb"; exit 1; }
"$bin/make_sample_tkb" "$tmp/h.tkb" --kind HEDGEHOG --rows 1000 || { echo "FAIL: make_sample_tkb"; exit 1; }

# ---- tk-info ----------------------------------------------------------------------------
"$info" "$tmp/s.tkb" >"$tmp/info" 2>"$tmp/err" || fail "tk-info good file: exit $?"
[ ! -s "$tmp/err" ] || fail "tk-info good file wrote stderr: $(cat "$tmp/err")"
for line in "file $tmp/s.tkb" "kind BRT" "version 1.0" "size $(stat -c %s "$tmp/s.tkb")" \
            "meta tool=make_sample_tkb" "meta rows=5" "meta gravity=9.81" \
            "meta x-future-key=tolerated by readers" \
            "array table f64 [5, 3] columns a,b,c" "array vec f32 [5]" "array idx i32 [5, 2]" \
            "array wide i64 [3]" "array cube u8 [2, 3, 4]" "array scalar f64 []" \
            "array empty f64 [0, 3] columns x,y,z"; do
  grep -qxF "$line" "$tmp/info" || fail "tk-info lacks line '$line'"
done
grep -qE '^checksum crc32c 0x[0-9a-f]{8} ok$' "$tmp/info" || fail "tk-info checksum line: $(grep checksum "$tmp/info")"
[ "$(grep -c '^array ' "$tmp/info")" -eq 7 ] || fail "tk-info array count"

"$info" --help >"$tmp/help" 2>&1 || fail "tk-info --help exit $?"
grep -q '^Usage: tk-info' "$tmp/help" || fail "tk-info --help text"
"$info" --version | grep -q '^tk-info (throwkit ' || fail "tk-info --version"
"$info" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] || fail "tk-info without FILE: want exit 2"
"$info" --bogus "$tmp/s.tkb" >/dev/null 2>"$tmp/err"; [ $? -eq 2 ] || fail "tk-info --bogus: want exit 2"

# Bad files: one line each on stderr, the good files still printed, exit 3 at the end.
head -c 100 "$tmp/s.tkb" >"$tmp/trunc.bad.tkb"
printf 'hello, not a tkb file\n' >"$tmp/garbage.bad.tkb"
"$info" "$tmp/s.tkb" "$tmp/missing.tkb" "$tmp/garbage.bad.tkb" "$tmp/trunc.bad.tkb" "$tmp/h.tkb" \
  >"$tmp/info" 2>"$tmp/err"
st=$?
[ $st -eq 3 ] || fail "tk-info with bad files: exit $st, want 3"
[ "$(grep -c '^kind ' "$tmp/info")" -eq 2 ] || fail "tk-info did not print both good files"
grep -qx 'kind HEDGEHOG' "$tmp/info" || fail "tk-info skipped the file after the bad ones"
[ "$(wc -l <"$tmp/err")" -eq 3 ] || fail "tk-info stderr is not 3 lines: $(cat "$tmp/err")"
grep -qxF "tk-info: $tmp/missing.tkb: cannot open: No such file or directory" "$tmp/err" || fail "missing: $(cat "$tmp/err")"
grep -qxF "tk-info: $tmp/garbage.bad.tkb: not a throwkit file (no THROWKIT magic)" "$tmp/err" || fail "garbage: $(cat "$tmp/err")"
grep -q "^tk-info: $tmp/trunc.bad.tkb: truncated" "$tmp/err" || fail "truncated: $(cat "$tmp/err")"
# One corrupted payload byte, a folder, empty input: one line each, exit 3.
cp "$tmp/s.tkb" "$tmp/corrupt.bad.tkb"
printf '\x7e' | dd of="$tmp/corrupt.bad.tkb" bs=1 seek=$(($(stat -c %s "$tmp/s.tkb") - 100)) conv=notrunc 2>/dev/null
mkdir "$tmp/dir.bad.tkb"
"$info" "$tmp/corrupt.bad.tkb" "$tmp/dir.bad.tkb" >"$tmp/info" 2>"$tmp/err"
st=$?
[ $st -eq 3 ] || fail "tk-info corrupted / folder: exit $st, want 3"
[ "$(wc -l <"$tmp/err")" -eq 2 ] || fail "tk-info stderr is not 2 lines: $(cat "$tmp/err")"
grep -q "^tk-info: $tmp/corrupt.bad.tkb: checksum mismatch" "$tmp/err" || fail "corrupted: $(cat "$tmp/err")"
grep -q "^tk-info: $tmp/dir.bad.tkb: is a directory" "$tmp/err" || fail "folder: $(cat "$tmp/err")"
"$info" - </dev/null >/dev/null 2>"$tmp/err"; st=$?
[ $st -eq 3 ] && grep -qx "tk-info: -: empty file, not a throwkit file" "$tmp/err" || fail "tk-info empty stdin: $st $(cat "$tmp/err")"
"$info" - <"$tmp/s.tkb" | grep -qx 'file -' || fail "tk-info - (stdin)"
"$info" - <"$tmp/s.tkb" | grep -qx 'array table f64 \[5, 3\] columns a,b,c' || fail "tk-info - arrays"

# ---- tk-dump CSV --------------------------------------------------------------------------
# check_csv ARRAY PYTHON-EXPR-OF-k HEADER: the CSV equals the formula, value by value, exactly.
check_csv() {
  local array=$1 expr=$2 header=$3
  "$dump" "$tmp/s.tkb" "$array" >"$tmp/$array.csv" 2>"$tmp/err" || { fail "tk-dump $array: exit $?"; return; }
  [ "$(head -n1 "$tmp/$array.csv")" = "$header" ] || fail "tk-dump $array header: $(head -n1 "$tmp/$array.csv")"
  "$py" - "$tmp/$array.csv" "$expr" <<'EOF' || fail "tk-dump $array values"
import sys
import numpy as np
path, expr = sys.argv[1], sys.argv[2]
rows = open(path).read().split("\n")[1:-1]
flat = [v for r in rows for v in r.split(",")]
for k, text in enumerate(flat):
    want = eval(expr, {"np": np, "k": k})
    got = int(text) if isinstance(want, int) else float(text)
    if got != want or repr(type(got)) != repr(type(want)):
        sys.exit(f"value {k}: got {text!r}, want {want!r}")
EOF
}
check_csv table '(-1.0 if k % 2 else 1.0) * ((k + 1) / 7.0)' 'a,b,c'
check_csv vec 'float(np.float32((k + 1) / 3.0))' 'vec'
check_csv idx '7 * k - 100' 'c0,c1'
check_csv wide '[-2**63, 0, 2**63 - 1][k]' 'wide'
check_csv cube '(11 * k) % 256' 'c0,c1,c2,c3'
check_csv scalar '9.81' 'scalar'
[ "$(wc -l <"$tmp/table.csv")" -eq 6 ] || fail "table.csv: want header + 5 rows"
[ "$(sed -n 2p "$tmp/table.csv")" = "0.14285714285714285,-0.2857142857142857,0.42857142857142855" ] ||
  fail "table row 1 text: $(sed -n 2p "$tmp/table.csv")"
[ "$(wc -l <"$tmp/cube.csv")" -eq 7 ] || fail "cube.csv: want header + 6 rows of the last axis"
[ "$(cat "$tmp/scalar.csv")" = "$(printf 'scalar\n9.81')" ] || fail "scalar.csv: $(cat "$tmp/scalar.csv")"
"$dump" "$tmp/s.tkb" empty >"$tmp/empty.csv" || fail "tk-dump empty"
[ "$(cat "$tmp/empty.csv")" = "x,y,z" ] || fail "empty.csv: $(cat "$tmp/empty.csv")"
"$dump" - table --csv <"$tmp/s.tkb" | cmp -s - "$tmp/table.csv" || fail "tk-dump from stdin differs"
mkdir "$tmp/o"
"$dump" "$tmp/s.tkb" table -o "$tmp/o/t.csv" || fail "tk-dump -o"
cmp -s "$tmp/o/t.csv" "$tmp/table.csv" || fail "tk-dump -o content"
[ "$(ls -A "$tmp/o")" = "t.csv" ] || fail "tk-dump -o left: $(ls -A "$tmp/o")"

# ---- tk-dump .npy: NumPy loads it with the stored dtype, shape and values ---------------------
for a in table vec idx wide cube scalar empty; do
  "$dump" "$tmp/h.tkb" "$a" --npy --wide -o "$tmp/o/$a.npy" || fail "tk-dump --npy --wide $a: exit $?"
done
# --long (the default): a table with column names is a structured array, one record a row.
"$dump" "$tmp/h.tkb" table --npy -o "$tmp/o/table-long.npy" || fail "tk-dump --npy table"
"$dump" "$tmp/h.tkb" idx --npy -o "$tmp/o/idx-long.npy" || fail "tk-dump --npy idx"
cmp -s "$tmp/o/idx-long.npy" "$tmp/o/idx.npy" || fail "tk-dump --npy of an array without names differs between --long and --wide"
"$py" - "$tmp/o" <<'EOF' || fail "numpy check of .npy exports"
import sys
import numpy as np
d = sys.argv[1]
n = 1000
def load(a):
    return np.load(f"{d}/{a}.npy", allow_pickle=False)
k = np.arange(3 * n)
want = {
    "table": (np.where(k % 2 == 1, -1.0, 1.0) * ((k + 1) / 7.0)).reshape(n, 3),
    "vec": ((np.arange(n) + 1) / 3.0).astype(np.float32),
    "idx": (7 * np.arange(2 * n) - 100).astype(np.int32).reshape(n, 2),
    "wide": np.array([np.iinfo(np.int64).min, 0, np.iinfo(np.int64).max], dtype=np.int64),
    "cube": ((11 * np.arange(24)) % 256).astype(np.uint8).reshape(2, 3, 4),
    "scalar": np.array(9.81),
    "empty": np.zeros((0, 3)),
}
for name, w in want.items():
    got = load(name)
    if got.dtype != w.dtype or got.shape != w.shape or not np.array_equal(got, w):
        sys.exit(f"{name}: got {got.dtype} {got.shape}, want {w.dtype} {w.shape}")
t = load("table-long")
if t.dtype.names != ("a", "b", "c") or t.shape != (n,):
    sys.exit(f"table --long: got {t.dtype} {t.shape}")
for j, c in enumerate("abc"):
    if not np.array_equal(t[c], want["table"][:, j]):
        sys.exit(f"table --long: field {c} differs")
EOF
"$dump" "$tmp/s.tkb" idx --npy -o - >"$tmp/o/stdout.npy" || fail "tk-dump --npy -o -"
"$py" -c "import numpy as np,sys; a=np.load(sys.argv[1]); sys.exit(a.shape!=(5,2))" "$tmp/o/stdout.npy" ||
  fail "npy on stdout"

# ---- tk-dump errors: one stderr line "tk-dump: ...", exit status, nothing written ---------
# dump_error STATUS PATTERN ARGS...
dump_error() {
  local want=$1 pattern=$2; shift 2
  rm -rf "$tmp/e"; mkdir "$tmp/e"
  (cd "$tmp/e" && "$dump" "$@" >"$tmp/stdout" 2>"$tmp/err")
  local got=$?
  [ $got -eq "$want" ] || fail "tk-dump $*: exit $got, want $want ($(cat "$tmp/err"))"
  [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "tk-dump $*: stderr not one line: $(cat "$tmp/err")"
  grep -q "^tk-dump: $pattern" "$tmp/err" || fail "tk-dump $*: message '$(cat "$tmp/err")' lacks '$pattern'"
  [ -z "$(ls -A "$tmp/e")" ] || fail "tk-dump $*: left $(ls -A "$tmp/e")"
  [ ! -s "$tmp/stdout" ] || fail "tk-dump $*: wrote to stdout"
}
dump_error 3 "$tmp/missing.tkb: cannot open" "$tmp/missing.tkb" table
dump_error 3 "$tmp/garbage.bad.tkb: not a throwkit file" "$tmp/garbage.bad.tkb" table
dump_error 3 "$tmp/trunc.bad.tkb: truncated" "$tmp/trunc.bad.tkb" table
dump_error 3 "$tmp/s.tkb: missing array 'nope'" "$tmp/s.tkb" nope -o out.csv
dump_error 3 "$tmp/trunc.bad.tkb: truncated" "$tmp/trunc.bad.tkb" table --npy -o out.npy
dump_error 3 "$tmp/corrupt.bad.tkb: checksum mismatch" "$tmp/corrupt.bad.tkb" table -o out.csv
dump_error 3 "$tmp/corrupt.bad.tkb: checksum mismatch" "$tmp/corrupt.bad.tkb" table --npy -o out.npy
dump_error 3 "$tmp/dir.bad.tkb: is a directory" "$tmp/dir.bad.tkb" table -o out.csv
dump_error 3 "$tmp/garbage.bad.tkb: not a throwkit file" "$tmp/garbage.bad.tkb" table --npy -o out.npy
dump_error 3 "-: empty file" - table -o out.csv </dev/null
dump_error 2 "need FILE and ARRAY" "$tmp/s.tkb"
dump_error 2 "--npy needs -o" "$tmp/s.tkb" table --npy
dump_error 2 "--csv, --npy and --format exclude" "$tmp/s.tkb" table --npy --csv -o x
dump_error 2 "unknown option" "$tmp/s.tkb" table --bogus
dump_error 2 "unexpected\\|need FILE and ARRAY" "$tmp/s.tkb" table extra -o out.csv
dump_error 4 "$tmp/e/no/dir/t.csv: cannot create" "$tmp/s.tkb" table -o "$tmp/e/no/dir/t.csv"
"$dump" --help | grep -q '^Usage: tk-dump' || fail "tk-dump --help"
"$dump" --version | grep -q '^tk-dump (throwkit ' || fail "tk-dump --version"

# ---- tk-info --get KEY / --json ---------------------------------------------------------------
[ "$("$info" --get gravity "$tmp/s.tkb")" = 9.81 ] || fail "tk-info --get gravity: '$("$info" --get gravity "$tmp/s.tkb")'"
[ "$("$info" --get x-future-key "$tmp/s.tkb")" = "tolerated by readers" ] || fail "tk-info --get with spaces"
"$info" --get no_such_key "$tmp/s.tkb" >"$tmp/out" 2>"$tmp/err"; st=$?
[ $st -eq 1 ] || fail "tk-info --get missing key: exit $st, want 1"
[ ! -s "$tmp/out" ] && [ ! -s "$tmp/err" ] || fail "tk-info --get missing key printed '$(cat "$tmp/out" "$tmp/err")'"
"$info" --get gravity "$tmp/missing.tkb" >/dev/null 2>"$tmp/err"; st=$?
[ $st -eq 3 ] || fail "tk-info --get on a missing file: exit $st, want 3"
"$info" --get gravity "$tmp/s.tkb" "$tmp/h.tkb" >/dev/null 2>"$tmp/err"; st=$?
[ $st -eq 2 ] && grep -qx "tk-info: --get reads one FILE, got 2" "$tmp/err" || fail "tk-info --get two files: $st $(cat "$tmp/err")"
"$info" --get gravity --json "$tmp/s.tkb" >/dev/null 2>"$tmp/err"; st=$?
[ $st -eq 2 ] || fail "tk-info --get with --json: exit $st, want 2"
"$info" --json "$tmp/s.tkb" "$tmp/h.tkb" >"$tmp/info.jsonl" 2>"$tmp/err" || fail "tk-info --json: exit $?"
[ "$(wc -l <"$tmp/info.jsonl")" -eq 2 ] || fail "tk-info --json: want one line per file"
head -n1 "$tmp/info.jsonl" | "$py" -m json.tool >/dev/null || fail "tk-info --json: not JSON (json.tool)"
# Every item of the text listing is in the JSON, and the JSON's checksum and size are the file's.
"$py" - "$tmp/info.jsonl" "$tmp/s.tkb" "$(stat -c %s "$tmp/s.tkb")" "$("$info" "$tmp/s.tkb" | sed -n 's/^checksum crc32c \(0x[0-9a-f]*\) ok$/\1/p')" <<'EOF2' || fail "tk-info --json content"
import json, sys
path, file, size, crc = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
docs = [json.loads(line) for line in open(path)]
d = docs[0]
assert list(d) == ["file", "kind", "version", "size", "checksum", "metadata", "arrays"], list(d)
assert d["file"] == file and d["kind"] == "BRT" and d["version"] == "1.0" and d["size"] == size, d
assert d["checksum"] == {"algorithm": "crc32c", "value": crc, "ok": True}, d["checksum"]
assert d["metadata"]["gravity"] == "9.81" and d["metadata"]["rows"] == "5", d["metadata"]
assert d["metadata"]["x-future-key"] == "tolerated by readers"
arrays = {a["name"]: a for a in d["arrays"]}
assert arrays["table"] == {"name": "table", "dtype": "f64", "shape": [5, 3], "columns": ["a", "b", "c"]}, arrays["table"]
assert arrays["cube"] == {"name": "cube", "dtype": "u8", "shape": [2, 3, 4], "columns": []}, arrays["cube"]
assert arrays["scalar"]["shape"] == [] and len(arrays) == 7
assert docs[1]["kind"] == "HEDGEHOG"
EOF2
"$info" --json "$tmp/s.tkb" "$tmp/garbage.bad.tkb" >"$tmp/out" 2>"$tmp/err"; st=$?
[ $st -eq 3 ] && [ "$(wc -l <"$tmp/out")" -eq 1 ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] ||
  fail "tk-info --json with a bad file: exit $st, $(wc -l <"$tmp/out") JSON lines"

# ---- tk-dump --format jsonl, aliases ------------------------------------------------------------
"$dump" "$tmp/s.tkb" table --format jsonl >"$tmp/table.jsonl" || fail "tk-dump --format jsonl: exit $?"
"$py" "$(dirname "$0")/jsonl_matches_csv.py" "$tmp/table.jsonl" "$tmp/table.csv" || fail "tk-dump jsonl differs from the CSV"
"$dump" "$tmp/s.tkb" table --format csv | cmp -s - "$tmp/table.csv" || fail "tk-dump --format csv differs from the default"
"$dump" "$tmp/s.tkb" table --csv --wide | cmp -s - "$tmp/table.csv" || fail "tk-dump --csv --wide of a table differs"
"$dump" "$tmp/s.tkb" idx --format jsonl | head -n1 | grep -qx '{"c0":-100,"c1":-93}' || fail "tk-dump jsonl integers"
"$dump" "$tmp/s.tkb" idx --format npy -o "$tmp/o/f.npy" && cmp -s "$tmp/o/f.npy" "$tmp/o/stdout.npy" ||
  fail "tk-dump --format npy differs from --npy"
dump_error 2 "--format: 'xml' is not one of csv, jsonl, npy" "$tmp/s.tkb" table --format xml
dump_error 2 "--long and --wide exclude each other" "$tmp/s.tkb" table --long --wide

# ---- tk-dump key columns of a hedgehog's gridded arrays ---------------------------------------
HB=(--keep 1 --dq 0.6 --d 0.2:0.2:0.8 --z 0.2:0.3:0.8 --phi -60:60:60deg --gamma 20:25:70deg -q)
"$bin/hedgehog-build" "${HB[@]}" -o "$tmp/hh.tkb" || fail "hedgehog-build sample"
"$bin/hedgehog-build" "${HB[@]}" --keep 2 -o "$tmp/hh2.tkb" || fail "hedgehog-build --keep 2 sample"
for a in d z phi gamma; do "$dump" "$tmp/hh.tkb" "$a" >"$tmp/$a.axis" || fail "tk-dump axis $a"; done
"$dump" "$tmp/hh.tkb" vmax >"$tmp/vmax.long" || fail "tk-dump vmax"
"$dump" "$tmp/hh.tkb" vmax --wide >"$tmp/vmax.wide" || fail "tk-dump vmax --wide"
"$dump" "$tmp/hh.tkb" dq_max >"$tmp/dq.long" || fail "tk-dump dq_max"
"$dump" "$tmp/hh2.tkb" config --format jsonl >"$tmp/config2.jsonl" || fail "tk-dump config (keep 2) jsonl"
"$dump" "$tmp/hh.tkb" vmax --npy -o "$tmp/o/vmax.npy" || fail "tk-dump vmax --npy"
"$dump" "$tmp/hh.tkb" vmax --npy --wide -o "$tmp/o/vmax_wide.npy" || fail "tk-dump vmax --npy --wide"
"$py" - "$tmp" "$("$info" --get joints "$tmp/hh.tkb")" <<'EOF2' || fail "tk-dump hedgehog key columns"
import csv, itertools, json, sys
import numpy as np
t, joints = sys.argv[1], sys.argv[2].split(",")
def table(p):
    with open(p) as f:
        r = list(csv.reader(f))
    return r[0], r[1:]
axes = {a: [float(r[0]) for r in table(f"{t}/{a}.axis")[1]] for a in ("d", "z", "phi", "gamma")}
cells = list(itertools.product(axes["d"], axes["z"], axes["phi"], axes["gamma"]))
head, rows = table(f"{t}/vmax.long")
assert head == ["d", "z", "phi", "gamma", "vmax"], head
assert len(rows) == len(cells), (len(rows), len(cells))
# The key columns are the stored grid axes, bit for bit, in C order (gamma fastest) ...
assert [tuple(map(float, r[:4])) for r in rows] == cells
# ... and the values are the wide dump's, in the same order.
whead, wrows = table(f"{t}/vmax.wide")
assert whead == [f"c{j}" for j in range(len(axes["gamma"]))], whead
assert [float(r[4]) for r in rows] == [float(v) for r in wrows for v in r]
assert any(float(r[4]) > 0 for r in rows), "no filled cell"
dhead, drows = table(f"{t}/dq.long")
assert dhead == ["d", "z", "phi", "gamma"] + joints and len(drows) == len(cells), dhead
# keep = 2: a counter column k after the grid keys.
c2 = [json.loads(l) for l in open(f"{t}/config2.jsonl")]
assert list(c2[0]) == ["d", "z", "phi", "gamma", "k", "config"], list(c2[0])
assert len(c2) == 2 * len(cells) and [r["k"] for r in c2[:4]] == [0, 1, 0, 1]
assert all(isinstance(r["config"], int) for r in c2)
# .npy: a structured array with the same named columns; --wide the stored 4-D array.
v = np.load(f"{t}/o/vmax.npy", allow_pickle=False)
assert v.dtype.names == ("d", "z", "phi", "gamma", "vmax") and v.shape == (len(cells),), v.dtype
assert list(v["vmax"]) == [float(r[4]) for r in rows] and list(v["phi"]) == [c[2] for c in cells]
w = np.load(f"{t}/o/vmax_wide.npy", allow_pickle=False)
assert w.shape == tuple(len(axes[a]) for a in ("d", "z", "phi", "gamma")) and list(w.ravel()) == list(v["vmax"])
EOF2

[ $fails -eq 0 ] && echo "cli_tk_tools: all checks passed"
exit $((fails > 0))
