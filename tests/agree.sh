# agree.sh, sourced by the shell tests that compare two renders:
#   agree LABEL A.exr B.exr MAX_REL [MAX_Z]
# passes when A's image mean is within MAX_REL (relative) of B's and, given MAX_Z, the z_rms
# of `nullray compare` (block differences over A's standard errors) is at most MAX_Z; prints
# the figures either way, FAIL at the end of the line when they disagree.
agree() {
    "$NULLRAY" compare "$2" "$3" | awk -v label="$1" -v max_rel="$4" -v max_z="${5:-}" '{
        for (i = 1; i <= NF; i++) if (split($i, kv, "=") == 2) v[kv[1]] = kv[2]
        rel = (v["mean_a"] - v["mean_b"]) / v["mean_b"]
        ok = rel <= max_rel && rel >= -max_rel && (max_z == "" || v["z_rms"] <= max_z)
        printf "%s: mean %.5f against %.5f (%+.3f%%)%s%s\n", label, v["mean_a"], v["mean_b"],
               100 * rel, max_z == "" ? "" : sprintf(", z_rms %.3f", v["z_rms"]),
               ok ? "" : "   FAIL"
        exit ok ? 0 : 1 }'
}
