"""Flag copied submissions: run over a folder of graded submissions.

Every grade record of the sealed grader (``results.json`` of ``otter run``, or the
files Gradescope's "Export Submissions" writes) carries a line
``rowcouple-sealed {"student_id": ..., "digest": ..., "notes": [...]}``: the ID the
answers were computed for, and a digest of the answers without the ID. Two records
with the same ID, or with the same answers (identical answer vectors), are flagged;
so is every record whose notes say that the notebook's ID is not the submitter's
(Gradescope's submission metadata).

    python3 assignments/flag_copies.py FOLDER        # prints the flags, exit status 1 if any
"""

import collections
import json
import pathlib
import sys

MARK = "rowcouple-sealed "


def records(folder):
    """``[(path, record)]`` of every grade record found under ``folder``."""
    out = []
    for path in sorted(pathlib.Path(folder).rglob("results.json")):
        try:
            data = json.loads(path.read_text())
        except (OSError, ValueError):
            continue
        text = data.get("output") or ""
        for line in text.splitlines():
            if line.startswith(MARK):
                out.append((path, json.loads(line[len(MARK):])))
                break
    return out


def flags(folder):
    """Human-readable flags: same drawn ID, identical answers, ID not the submitter's."""
    recs = records(folder)
    by_id, by_digest = collections.defaultdict(list), collections.defaultdict(list)
    out = []
    for path, r in recs:
        if r.get("student_id"):
            by_id[r["student_id"].strip().lower()].append(path)
        if r.get("digest"):
            by_digest[r["digest"]].append(path)
        for note in r.get("notes", []):
            if "is not the submitter's ID" in note:
                out.append(f"ID mismatch: {path}: {note}")
    for sid, paths in sorted(by_id.items()):
        if len(paths) > 1:
            out.append(f"same drawn ID {sid!r}: " + ", ".join(map(str, paths)))
    for digest, paths in sorted(by_digest.items()):
        if len(paths) > 1:
            out.append(f"identical answers ({digest[:12]}): " + ", ".join(map(str, paths)))
    return out


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print(__doc__)
        return 2
    found = flags(argv[0])
    print(f"{len(records(argv[0]))} grade records")
    for f in found:
        print(f)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
