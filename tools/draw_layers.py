"""Draw the package's layers and the imports between them: docs/figures/layers.png.

Reads the imports from the code itself (grimp, which import-linter uses to check the
layer contracts of pyproject.toml), so the picture cannot drift from the code:

    python tools/draw_layers.py            # writes docs/figures/layers.png
    python tools/draw_layers.py --print    # the same in words

Left: each layer is a band, lowest at the bottom, listing its modules with their line
counts. Right: how many module-to-module imports run from each layer (row) to each
other layer (column); the cells above the diagonal would run up, and must stay empty.
"""

import argparse
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

LAYERS = ["base", "flow", "isolated", "coupling", "response", "pictures", "paper", "teaching", "cli"]
SAYS = {
    "base": "errors, input checks, the supported domain, BLAS threads",
    "flow": "the stream, the rows in it and the waves it carries",
    "isolated": "one blade row alone: the flat-plate cascade behind one interface",
    "coupling": "rows together: the wave system, sweeps, the direct tandem solve",
    "response": "structure + aerodynamics: flutter, forced response, noise",
    "pictures": "plots, the rows to scale, the wave field, widgets",
    "paper": "Buffum's figures and claims, the reconstruction, `rowcouple figures`",
    "teaching": "the notebooks' exercises, draws and feedback",
    "cli": "the `rowcouple` command",
}


def layer_of(module):
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in LAYERS else None


def read():
    import grimp

    graph = grimp.build_graph("rowcouple")
    modules = {layer: [] for layer in LAYERS}
    arrows = {}
    for module in sorted(graph.modules):
        layer = layer_of(module)
        if layer is None:
            continue
        path = ROOT / (module.replace(".", "/") + ".py")
        if not path.exists():
            path = ROOT / module.replace(".", "/") / "__init__.py"
        if path.name != "__init__.py":
            modules[layer].append((module.split(".")[-1], len(path.read_text().splitlines())))
        for target in graph.find_modules_directly_imported_by(module):
            other = layer_of(target)
            if other is not None and other != layer:
                arrows[layer, other] = arrows.get((layer, other), 0) + 1
    return modules, arrows


def draw(modules, arrows, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.patches import FancyBboxPatch

    n = len(LAYERS)
    fig, (ax, mx) = plt.subplots(1, 2, figsize=(14, 0.8 * n + 1.0), width_ratios=(1.55, 1.0))
    ax.set_xlim(0, 10)
    ax.set_ylim(-0.1, n)
    ax.axis("off")
    for k, layer in enumerate(LAYERS):
        ax.add_patch(FancyBboxPatch((0.05, k + 0.1), 9.85, 0.75, boxstyle="round,pad=0.02",
                                    fc="#e8eef5", ec="#506680", lw=1.0))
        ax.text(0.2, k + 0.66, f"{k + 1}  {layer}", fontsize=11, weight="bold", va="center")
        ax.text(2.3, k + 0.66, SAYS[layer], fontsize=8.5, va="center", color="#333333")
        names = ", ".join(f"{name} {lines}" for name, lines in modules[layer])
        ax.text(0.2, k + 0.3, names, fontsize=7.5, va="center", family="monospace", color="#1f3550")
    ax.set_title("The layers, lowest first; a module's lines beside its name", fontsize=10, loc="left")

    counts = np.zeros((n, n), dtype=int)
    for (src, dst), count in arrows.items():
        counts[LAYERS.index(src), LAYERS.index(dst)] = count
    up = int(np.triu(counts, 1).sum())
    shown = np.where(counts > 0, counts, np.nan)
    mx.imshow(shown, origin="lower", cmap="Blues", vmin=0, vmax=max(1, counts.max()) * 1.3)
    for i in range(n):
        for j in range(n):
            if i < j:
                mx.add_patch(plt.Rectangle((j - 0.5, i - 0.5), 1, 1, fc="#fbeaea", ec="none"))
            if counts[i, j]:
                mx.text(j, i, str(counts[i, j]), ha="center", va="center", fontsize=9,
                        color="#c0392b" if j > i else "#10253f")
    mx.set_xticks(range(n), LAYERS, rotation=45, ha="right", fontsize=8.5)
    mx.set_yticks(range(n), LAYERS, fontsize=8.5)
    mx.set_xlabel("the layer imported")
    mx.set_ylabel("the layer that imports")
    mx.set_title(f"Imports between layers ({sum(arrows.values())}); the pink half would run up: {up}",
                 fontsize=10, loc="left")
    fig.suptitle("rowcouple in layers: each may import only the layers below it", fontsize=12, x=0.01, ha="left")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    return int(sum(arrows.values())), up


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--print", action="store_true", help="print the layers and arrows instead of drawing")
    parser.add_argument("--out", default=str(ROOT / "docs" / "figures" / "layers.png"))
    args = parser.parse_args(argv)
    modules, arrows = read()
    if args.print:
        for layer in reversed(LAYERS):
            uses = ", ".join(f"{dst} ({n})" for (src, dst), n in sorted(arrows.items()) if src == layer)
            print(f"{layer:9s} {', '.join(name for name, _ in modules[layer])}\n          imports: {uses or '-'}")
        return 0
    total, up = draw(modules, arrows, args.out)
    print(f"wrote {args.out}: {total} imports between layers, {up} running up")
    return 1 if up else 0


if __name__ == "__main__":
    sys.exit(main())
