"""Regenerate the README gallery section (figure tables and reproduction cards).

    python3 tools/make_gallery.py          # rewrite README.md
    python3 tools/make_gallery.py --check  # exit 1 if README.md is not current

Reads docs/figures/claims.csv (faithful model) and docs/figures/paper/claims.csv
(the reconstruction); run `rowcouple figures --out docs/figures` and
`rowcouple figures --out docs/figures/paper --variant paper` first.
"""

import argparse
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from rowcouple.paper import figures  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="only check that README.md is current")
    args = parser.parse_args(argv)
    readme = ROOT / "README.md"
    new = figures.update_readme(readme, ROOT / "docs/figures/claims.csv", ROOT / "docs/figures/paper/claims.csv")
    if args.check:
        if new != readme.read_text(encoding="utf-8"):
            print("README.md gallery is stale: run python3 tools/make_gallery.py", file=sys.stderr)
            return 1
        return 0
    readme.write_text(new, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
