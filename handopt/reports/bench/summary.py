"""The human-readable report of a ``handopt bench`` run (:func:`handopt.reports.bench.run`'s result)."""
from __future__ import annotations


def summary(res: dict) -> str:
    """Human-readable figures and ratios."""
    L = []
    m = res["machine"]
    L.append(f"machine: {m['cores']} cores ({m['cpu']}), torch {m['torch']} ({m['torch_threads']} threads), "
             f"GPy {m['gpy'] or 'unavailable'}, native kernel {'yes' if m['native_kernel'] else 'no'} "
             f"(projection: {m.get('projection_kernel', '?')}), "
             f"ISA {' '.join(m.get('isa', [])) or '?'}"
             f"{''.join(f', {k}={v}' for k, v in m.get('kernel_env', {}).items())}, "
             f"sgemm GFLOP/s by threads {', '.join(f'{k}: {v:.0f}' for k, v in m['sgemm_gflops_by_threads'].items())}; "
             f"load average at start {res['load_average_start'][0]:.2f}, at end {res['load_average_end'][0]:.2f}")
    pr = res.get("projection", {})
    if "sets" in pr:
        L.append(f"projection (N={pr['n_centres']} centres, {pr['dim']}-D, {pr['repeats']}; "
                 f"{pr.get('projector', '?')}, kernel {pr.get('projection_kernel', '?')}):")
        ch = pr.get("projector_choice")
        if ch:
            L.append(f"  automatic choice: {ch.get('projector')} ({ch.get('why')}); the others in this run, "
                     "poses/s as a fraction of the chosen one's: " + (", ".join(
                         f"{n} ({a['kernel']}) x{a['vs_chosen']:.2f}"
                         for n, a in pr["all_sets"].get("alternatives", {}).items())
                         or "none"))
        for name, e in list(pr["sets"].items()) + [("ALL", pr["all_sets"])]:
            g = (f", GPy {e['gpy_poses_per_s']:,.0f}/s (x{e['speedup_vs_gpy']:.1f})" if "gpy_poses_per_s" in e else "")
            g += "".join(f", {n} {a['poses_per_s']:,.0f}/s (x{a['vs_chosen']:.2f} of chosen)"
                         for n, a in e.get("alternatives", {}).items())
            L.append(f"  {name:12s} fast {e['fast_poses_per_s']:>10,.0f}/s  "
                     f"dense64 {e['dense64_poses_per_s']:>9,.0f}/s "
                     f"(x{e['speedup_vs_dense64']:.1f})  dense32 {e['dense32_poses_per_s']:>9,.0f}/s "
                     f"(x{e['speedup_vs_dense32']:.1f}){g}; max dev {e['fast_max_dev']:.1e}")
    elif pr:
        L.append(f"projection: {pr}")
    ev = res.get("evaluation", {})
    d = ev.get("designs_20k", {})
    if "fast_designs_per_min" in d:
        L.append(f"evaluation, 20 000 samples: {d['fast_designs_per_min']:.0f} designs/min (reference "
                 f"{d['reference_designs_per_min']:.0f}, x{d['speedup']:.1f}); "
                 f"AI equal {d['ai_equal_on_reference_designs']}")
    for k, e in ev.items():
        if k.startswith("million_") and "fast_seconds" in e:
            r = (f"; reference {e['reference_samples_per_s']:,.0f} samples/s (x{e['speedup']:.1f}), "
                 f"AI equal at {e['reference_n_samples']}: {e['ai_equal_at_reference_n']}" if "speedup" in e else "")
            L.append(f"evaluation, 1e6 samples, {e['hand']}: {e['fast_seconds']:.2f} s "
                     f"({e['fast_samples_per_s']:,.0f} samples/s), peak RSS {e['peak_rss_mib']:.0f} MiB{r}")
        elif k.startswith("million_"):
            L.append(f"evaluation {k}: {e}")
    for n, e in res.get("soft", {}).items():
        if "seconds_forward_backward" in e:
            r = (f"; all-pairs autograd {e['naive_seconds_forward_backward']:.3f} s (x{e['speedup_vs_naive']:.1f}), "
                 f"peak {e['naive_peak_rss_mib']:.0f} MiB, |value diff| {e['value_abs_diff']:.1e}, max |grad diff| "
                 f"{e['grad_max_abs_diff']:.1e}" if "speedup_vs_naive" in e else "")
            L.append(f"soft AI, {int(n):,} points: forward+backward {e['seconds_forward_backward']:.3f} s, peak RSS "
                     f"{e['peak_rss_mib']:.0f} MiB (before {e['rss_before_mib']:.0f}){r}")
        else:
            L.append(f"soft AI {n}: {e}")
    f = res.get("fit", {})
    if "handopt_seconds_to_target" in f:
        g = ""
        if "gpy_seconds" in f:
            g = (f"; GPy {f['gpy_seconds_to_target']:.1f} s (x{f['speedup_vs_gpy']:.1f})" if f.get("gpy_reached_target")
                 else f"; GPy did not reach it in {f['gpy_seconds']:.0f} s (best {f['gpy_best_nll']:.1f}; "
                      f">= x{f['speedup_vs_gpy_lower_bound']:.1f})")
            g += f"; initial NLL handopt {f['handopt_nll_init']:.3f} / GPy {f['gpy_nll_init']:.3f}"
        elif "gpy" in f:
            g = f"; GPy {f['gpy']}"
        L.append(f"fit (exact, N={f['n_train']}): handopt {f['handopt_seconds_to_target']:.1f} s to NLL "
                 f"{f['target_nll']:.1f}{g}")
    for hand, h in (res.get("physics", {}).get("hands") or {}).items():
        L.append(f"physics: grasp test of {hand}, {res['physics']['n_grasps']} grasp types x {h['repeats']} trials "
                 f"on {h.get('workers', 1)} processes: {h['seconds']:.1f} s, {h['grasps_held']} held; the study "
                 f"trials' subset ({h.get('quick_trials', '?')} trials): {h.get('quick_seconds', float('nan')):.1f} s, "
                 f"{h.get('quick_grasps_held', '?')} held")
    mem = res.get("memory", {})
    if "peak_ratio" in mem:
        a, b = (mem[str(n)] for n in mem["sizes"])
        L.append(f"memory, score michelangelo: peak RSS {a['peak_rss_mib']:.0f} MiB at {a['n_samples']:,} samples "
                 f"({a['seconds']:.1f} s), {b['peak_rss_mib']:.0f} MiB at {b['n_samples']:,} ({b['seconds']:.1f} s): "
                 f"x{mem['peak_ratio']:.2f}")
    elif mem:
        L.append(f"memory: {mem}")
    for name, tg in res.get("targets", {}).items():
        if isinstance(tg, dict) and "met" not in tg:
            L.append(f"target {name}: " + ", ".join(f"{k} {'met' if v['met'] else 'NOT met'}" for k, v in tg.items()))
        elif name == "projection_first_set_ratio":
            L.append(f"target {name}: {tg['set']} at x{tg['value']:.2f} of the others' median "
                     f"(at least x{tg['target']:.1f}) {'met' if tg['met'] else 'NOT met'}")
        else:
            L.append(f"target {name}: {'met' if tg['met'] else 'NOT met'}")
    b = res.get("build", {})
    if "build_seconds" in b:
        L.append(f"build from {b['n_train']:,} recorded training poses ({b['threads']} threads"
                 + (f", GP-LVM fitted on {b['n_fitted']:,}" if "n_fitted" in b else "") + "): "
                 f"{b['build_seconds']:.0f} s (read/check/encode {b['load_check_encode_seconds']:.0f} s, fit "
                 f"{b['fit_seconds']:.0f} s, {b['iterations']} iterations), peak RSS {b['peak_rss_mib']:.0f} MiB; "
                 f"target <= 300 s {'met' if b['met'] else 'NOT met'}")
    elif b:
        L.append(f"build: {b}")
    c = res.get("capability", {})
    if "hands" in c:   # capability AI (handopt.measures.capability)
        L.append(f"capability AI, {c['poses']} human test poses (search {c['search']}): "
                 f"at most {c['max_seconds']:.1f} s "
                 f"a hand; subset (sample stride {c['subset_stride']}) error at most {c['max_abs_subset_error']:.2f} "
                 f"points; doubling samples, steps and starts changes it by at most {c['max_abs_doubled_change']:.2f}")
        if "max_estimate_seconds" in c:
            L.append(f"  study-trial estimate ({c['estimate']['per_cell']} test poses a grid cell; OpenMP wait policy "
                     f"{c.get('omp_wait_policy', '?')}): at most {c['max_estimate_seconds']:.2f} s a hand, "
                     "error at most "
                     f"{c['max_abs_estimate_error']:.2f} points of capability AI and "
                     f"{c['max_abs_estimate_auc_error']:.2f} of capability AUC")
        for name, e in c["hands"].items():
            dbl = f", doubled {e['doubled_ai']:.2f}" if "doubled_ai" in e else ""
            est = (f", estimate {e['estimate_ai']:.2f} / AUC {e['estimate_auc']:.2f} ({e['estimate_seconds']:.2f} s)"
                   if "estimate_ai" in e else "")
            L.append(f"  {name:24s} {e['drives']:>2} drives  {e['ai_capability']:6.2f} %  {e['seconds']:5.1f} s  "
                     f"subset {e['subset_ai']:6.2f} ({e['subset_seconds']:.1f} s){dbl}{est}")
    L.append(f"total {res['total_seconds']:.0f} s")
    return "\n".join(L)
