"""The benchmark's results: results.json, results.md and a confusion-matrix figure per variant."""

import json
from pathlib import Path


def _f(x):
    return "n/a" if x is None else f"{x:.3f}"


def variant_markdown(name, v):
    lines = [f"## {name}: {v['description']}", "",
             f"Classifier (chosen on simulated runs): **{v['model']}**; balanced accuracy on the real "
             f"recordings **{_f(v['balanced_accuracy'])}** (accuracy {_f(v['accuracy'])}, by window "
             f"{_f(v['window_balanced_accuracy'])}); sim-vs-real domain AUC on healthy windows "
             f"**{_f(v['domain_auc_healthy']['features'])}** (with the spectral shape "
             f"{_f(v['domain_auc_healthy']['features+spectrum'])}), on all windows "
             f"{_f(v['domain_auc_all']['features'])}.", "",
             "Simulated cross-validation (balanced accuracy, folds by resonance band): " +
             ", ".join(f"{n} {_f(s['mean'])}" for n, s in v["sim_cv"].items()) + ".", "",
             "| true \\ called | " + " | ".join(v["confusion"]["labels"]) + " | recall |",
             "|---" * (len(v["confusion"]["labels"]) + 2) + "|"]
    for lab, row in zip(v["confusion"]["labels"], v["confusion"]["matrix"]):
        n = sum(row)
        rec = _f(row[v["confusion"]["labels"].index(lab)] / n) if n else "n/a"
        lines.append(f"| {lab} | " + " | ".join(map(str, row)) + f" | {rec} |")
    lines += ["", "| set-up | recordings | correct | simulated runs | sim CV |", "|---|---|---|---|---|"]
    for k, s in v["per_setup"].items():
        lines.append(f"| {k} | {s['recordings']} | {s['correct']} | {s['simulated_runs']} | {_f(s['sim_cv'])} |")
    lines += ["", "| recording | label | called | windows |", "|---|---|---|---|"]
    for r in v["records"]:
        lines.append(f"| {r['recording']} | {r['label']} | {r['call']} | {r['windows']} |")
    return "\n".join(lines)


def summary(results):
    rows = ["| variant | balanced accuracy | accuracy | healthy AUC | healthy AUC (+spectrum) | all-class AUC | sim CV |",
            "|---|---|---|---|---|---|---|"]
    for name, v in results["variants"].items():
        rows.append(f"| {name} | {_f(v['balanced_accuracy'])} | {_f(v['accuracy'])} | "
                    f"{_f(v['domain_auc_healthy']['features'])} | {_f(v['domain_auc_healthy']['features+spectrum'])} | "
                    f"{_f(v['domain_auc_all']['features'])} | {_f(v['sim_cv'][v['model']]['mean'])} |")
    return "\n".join(rows)


def ablation(results):
    """Each rig-no-X variant against the full rig: what the feature is worth."""
    vs = results["variants"]
    full = "field" if "field" in vs else None
    offs = [n for n in vs if full and n.startswith(full + "-no-")]
    if not offs:
        return ""
    base = vs[full]
    rows = [f"Ablation: each realism feature switched off, against `{full}` "
            f"(balanced accuracy {_f(base['balanced_accuracy'])}, healthy AUC "
            f"{_f(base['domain_auc_healthy']['features'])}).", "",
            "| switched off | balanced accuracy | change | healthy AUC | sim CV |", "|---|---|---|---|---|"]
    for n in offs:
        v = vs[n]
        d = v["balanced_accuracy"] - base["balanced_accuracy"]
        rows.append(f"| {n[len(full) + 4:]} | {_f(v['balanced_accuracy'])} | {d:+.3f} | "
                    f"{_f(v['domain_auc_healthy']['features'])} | {_f(v['sim_cv'][v['model']]['mean'])} |")
    return "\n".join(rows)


def confusion_figure(results, path: Path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    vs = results["variants"]
    fig, axes = plt.subplots(1, len(vs), figsize=(4.2 * len(vs), 4), squeeze=False)
    for ax, (name, v) in zip(axes[0], vs.items()):
        labels, m = v["confusion"]["labels"], v["confusion"]["matrix"]
        ax.imshow(m, cmap="Blues")
        top = max(max(row) for row in m) or 1
        for i, row in enumerate(m):
            for j, c in enumerate(row):
                ax.text(j, i, str(c), ha="center", va="center", color="white" if c > top / 2 else "black")
        ax.set_xticks(range(len(labels)), labels, rotation=30)
        ax.set_yticks(range(len(labels)), labels)
        ax.set_xlabel("called")
        ax.set_ylabel("true")
        ax.set_title(f"{name}: bal. acc. {_f(v['balanced_accuracy'])}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write(results, out: Path):
    out.mkdir(parents=True, exist_ok=True)
    (out / "results.json").write_text(json.dumps(results, indent=1) + "\n")
    md = ["# Sim-to-real benchmark", "", f"Set-ups: {', '.join(results['setups'])}; "
          f"configuration {results['config']}; {results['features']} features; {results['wall_s']} s.", "",
          summary(results), "", ablation(results), ""]
    md += [variant_markdown(n, v) + "\n" for n, v in results["variants"].items()]
    (out / "results.md").write_text("\n".join(md))
    confusion_figure(results, out / "confusion.png")


if __name__ == "__main__":  # rewrite results.md and confusion.png from a results.json
    import sys
    p = Path(sys.argv[1])
    write(json.loads(p.read_text()), p.parent)
