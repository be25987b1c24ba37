// The floor's RGB shadow ratio at every receiver for one light: prtar.visibility.floor's
// floor_shadow_ratio, line for line (the page cannot run Python). The asset keeps each
// receiver's occluded upper-hemisphere directions as runs [start, stop) of the cube grid's
// flat direction index; the light brings T(ω) = L(ω) ω_z dΩ on that grid (6R² × 3). With
// the running sum C of T:  ratio = 1 − Σ_runs (C[stop] − C[start]) / Σ_ω T(ω), clipped to
// [0, 1], and 1 under a black sky. Sums in float64, as numpy's.
export function floorShadowRatio(indptr, runs, weights) {
  const d = weights.length / 3;
  const running = new Float64Array(3 * (d + 1));
  for (let i = 0; i < d; i++) {
    for (let c = 0; c < 3; c++) running[3 * (i + 1) + c] = running[3 * i + c] + weights[3 * i + c];
  }
  const total = running.subarray(3 * d, 3 * d + 3);
  const p = indptr.length - 1;
  const ratio = new Float32Array(3 * p);
  for (let k = 0; k < p; k++) {
    const blocked = [0, 0, 0];
    for (let r = indptr[k]; r < indptr[k + 1]; r++) {
      const start = runs[2 * r];
      const stop = runs[2 * r + 1];
      for (let c = 0; c < 3; c++) blocked[c] += running[3 * stop + c] - running[3 * start + c];
    }
    for (let c = 0; c < 3; c++) {
      const v = total[c] > 0 ? 1 - blocked[c] / total[c] : 1;
      ratio[3 * k + c] = Math.min(Math.max(v, 0), 1);
    }
  }
  return ratio;
}
