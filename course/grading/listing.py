"""``python -m course items [--json] [--notebook NAME]``: every graded item, in one list.

For each item: its id, its notebook and whether that is a lesson or an exercise, its
points, whether it is graded automatically (``auto``; ``explorer`` for an answer read from
an explorer's state) or by the instructor (``manual``),
the sample questions of 7.8 and the objectives of 7.0 it covers and, for a written
answer, its rubric (the criteria the instructor marks with ``grade --manual``).

The text form groups the items by notebook; ``--json`` writes one object::

    {"items": [{"id": ..., "notebook": ..., "notebook_kind": "exercise", "points": 2,
                "kind": "manual", "type": "manual", "auto": false,
                "sample_questions": ["7.8.1"],
                "objectives": [], "hints": 0,
                "rubric": [{"criterion": ..., "points": 1, "text": ...}, ...]}, ...],
     "notebooks": [{"name": ..., "kind": ..., "items": 8, "points": 15,
                    "auto_points": 9, "manual_points": 6}, ...],
     "total_points": ...}
"""

import argparse
import json
import sys
import textwrap

from course.grading import registry
from course.grading.catalogue import OBJECTIVES, SAMPLE_QUESTIONS
from course.grading.results import format_points

__all__ = ["describe_item", "format_items", "items_table", "main_items"]


#: How the text listing names each type of item.
_TYPE_NAMES = {"manual": "written"}


def describe_item(item, answers=False):
    """Return the JSON-ready description of one item; with ``answers``, its model answer
    too (a lesson try's, from its catalogue's ``MODEL_ANSWERS``), for the instructor."""
    data = {
        "id": item.id,
        "notebook": item.notebook,
        "notebook_kind": item.notebook_kind,
        "points": item.points,
        # an answer read from an explorer's state is graded automatically too ("auto")
        "kind": "explorer" if item.kind == "explorer" else ("auto" if item.auto else "manual"),
        "type": item.kind,
        "auto": item.auto,
        "sample_questions": [t for t in item.covers if t in SAMPLE_QUESTIONS],
        "objectives": [t for t in item.covers if t in OBJECTIVES],
        "hints": len(item.hints),
    }
    if not item.auto:
        data["rubric"] = [c.as_dict() for c in item.rubric]
    model_answer = getattr(item, "model_answer", None)
    if answers and model_answer:
        data["model_answer"] = model_answer
    return data


def items_table(items=None, answers=False):
    """Return ``{"items", "notebooks", "total_points"}`` for the items (default: all)."""
    items = registry.all_items() if items is None else list(items)
    described = [describe_item(item, answers) for item in items]
    notebooks = {}
    for d in described:
        nb = notebooks.setdefault((d["notebook_kind"], d["notebook"]), {
            "name": d["notebook"], "kind": d["notebook_kind"], "items": 0, "points": 0,
            "auto_points": 0, "manual_points": 0})
        nb["items"] += 1
        nb["points"] += d["points"]
        nb[("auto" if d["auto"] else "manual") + "_points"] += d["points"]
    return {"items": described, "notebooks": list(notebooks.values()),
            "total_points": sum(d["points"] for d in described)}


def format_items(table):
    """The text listing: a heading per notebook, one line per item, rubrics indented."""
    lines = []
    width = max([len(d["id"]) for d in table["items"]] + [4])
    by_notebook = {}
    for d in table["items"]:
        by_notebook.setdefault((d["notebook_kind"], d["notebook"]), []).append(d)
    for nb in table["notebooks"]:
        lines.append(f"{nb['name']} ({nb['kind']}): {nb['items']} items, "
                     f"{format_points(nb['points'])} points "
                     f"({format_points(nb['auto_points'])} auto, "
                     f"{format_points(nb['manual_points'])} manual)")
        for d in by_notebook[(nb["kind"], nb["name"])]:
            covers = ", ".join(d["sample_questions"] + d["objectives"]) or "-"
            lines.append(f"  {d['id']:<{width}}  {format_points(d['points']):>3}  "
                         f"{d['kind']:<6}  {_TYPE_NAMES.get(d['type'], d['type']):<8}  "
                         f"covers {covers}")
            for c in d.get("rubric", ()):
                head = f"{'':<{width}}       - {c['criterion']} ({format_points(c['points'])}): "
                wrapped = textwrap.wrap(c["text"], width=max(40, 100 - len(head)))
                lines.append("  " + head + (wrapped[0] if wrapped else ""))
                lines.extend("  " + " " * len(head) + more for more in wrapped[1:])
            if "model_answer" in d:
                lines.append(f"  {'':<{width}}       model answer:")
                lines.extend(f"  {'':<{width}}         {line}"
                             for line in d["model_answer"].strip().splitlines())
        lines.append("")
    count = len(table["notebooks"])
    lines.append(f"{len(table['items'])} items, {format_points(table['total_points'])} "
                 f"points in {count} notebook{'' if count == 1 else 's'}")
    return "\n".join(lines)


def main_items(argv=None):
    """Entry point of ``python -m course items``; returns the exit status."""
    parser = argparse.ArgumentParser(
        prog="python -m course items",
        description="List every graded item: id, notebook, points, auto or manual, the "
                    "sample questions and objectives it covers, and the rubric of each "
                    "written answer.")
    parser.add_argument("--json", action="store_true", help="write JSON to stdout")
    parser.add_argument("--answers", action="store_true",
                        help="show each lesson try's model answer (for the instructor)")
    parser.add_argument("--notebook", metavar="NAME",
                        help="only the items of this notebook (its stem)")
    args = parser.parse_args(argv)
    try:
        items = registry.all_items()
    except registry.CatalogueError as exc:
        print(f"cannot load the catalogues: {exc}", file=sys.stderr)
        return 2
    if args.notebook is not None:
        items = [item for item in items if item.notebook == args.notebook]
        if not items:
            names = ", ".join(registry.notebook_names())
            parser.error(f"--notebook: no items for {args.notebook!r} (notebooks with "
                         f"items: {names})")
    table = items_table(items, answers=args.answers)
    if args.json:
        print(json.dumps(table, indent=1, ensure_ascii=False))
    else:
        print(format_items(table))
    return 0
