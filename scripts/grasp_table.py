#!/usr/bin/env python3
"""The lift table of a grasp planner (gaze.grasp.oneshot by default, docs/grasping.md): for each of the
paper's 14 objects, a World is built from gaze.camera.sim views (a complete cloud from many views, and a single-view partial cloud),
grasps are planned (oneshot: the `fast` profile), and the top-ranked one is executed by gaze.robot.sim.

    python3 scripts/grasp_table.py                       # 14 objects, 12 views vs 1 view
    python3 scripts/grasp_table.py --objects coke mug1 --complete-views 34 --single-view 0
    python3 scripts/grasp_table.py --plugins build/lib/gaze/plugins --top 3
    python3 scripts/grasp_table.py --clouds complete --seed 12       # the complete clouds only
    python3 scripts/grasp_table.py --config '{"profile": "fast", "collision_weight": 20000}'
    python3 scripts/grasp_table.py --planner gaze.grasp.fingertip --config '{}'
    python3 scripts/grasp_table.py --top 10 --records lifts.jsonl   # every executed grasp, for analysis

Prints a Markdown table (one row per object) and the totals. With --top N > 1 a row also says how
many of the N best grasps lift (the first is what the totals count). --records appends one JSON line
per executed grasp (fsync'd as it is written): its cloud, rank and planner's numbers, the contact
summaries below, the outcome, and the robot's account of the lift's phases (where the object went
and how hard the hand gripped it after each phase; docs/robot-sim.md); the line of rank 0 also has
the planner's lift-check lines when it ran the check (oneshot's `lift_check`, docs/grasping.md).
"""

import argparse
import json
import math
import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cli import gaze, lift_log, run  # noqa: E402  (gaze from the checkout when not installed)
from sim_views import PAPER14, VIEW_CENTRE, object_scene  # noqa: E402


def spread(count, total=34):
    """`count` view indices spread over the 34 candidate views (all of them when count ≥ 34)."""
    if count >= total:
        return list(range(total))
    return sorted({round(i * total / count) % total for i in range(count)})


def world_from_views(ctx, scene, hand, views, indices):
    """A World whose Γ is integrated from the sim-camera frames at the `indices` views."""
    camera = ctx.create("gaze.camera.sim", {"scene": scene})
    world = gaze.World({"hand": hand})
    for step, index in enumerate(indices):
        world.integrate_frame(camera.capture(views[index].pose, seed=step))
    return world


def trial(ctx, scene, hand, views, indices, top, seed, planner_id, config, accounts, checks):
    """([(grasp, outcome, phase account or None)] of the `top` best grasps, grasp count, planning
    seconds) on the cloud of `indices`. `accounts` and `checks` are the lists the context's log
    (cli.lift_log) appends the robot's accounts and the planner's lift-check lines to; they stay
    empty when the log is not at debug level."""
    world = world_from_views(ctx, scene, hand, views, indices)
    checks.clear()
    try:
        planner = ctx.create(planner_id, config)
        started = time.monotonic()
        grasps = planner.plan(world, seed=seed)
        seconds = time.monotonic() - started
    finally:
        world.close()
    robot = ctx.create("gaze.robot.sim", {"scene": scene})
    executed = []
    for g in grasps[:top]:
        accounts.clear()
        outcome = robot.execute(g)
        executed.append((g, outcome, accounts[-1] if accounts else None))
    return executed, len(grasps), seconds


def contact_summary(grasp):
    """What the planner's contacts say before any lift: the links in contact and |Σ w n|, the
    weighted mean of the contact normals (0 when they oppose exactly, 1 when they all face one way)."""
    weight = sum(c.weight for c in grasp.contacts)
    mean = [sum(c.weight * c.normal[k] for c in grasp.contacts) / weight if weight > 0 else 0.0 for k in range(3)]
    return {"links_in_contact": len({c.link for c in grasp.contacts}),
            "mean_normal_length": math.sqrt(sum(v * v for v in mean))}


def record_line(planner, name, cloud, indices, seed, rank, grasp, outcome, phases, checks):
    """One --records line; `planner` is (component id, config); `checks`, the plan's lift-check
    lines, go with rank 0 only."""
    numbers = grasp.to_dict()  # its NaNs are already None
    return {"planner": planner[0], "config": planner[1], "object": name, "cloud": cloud, "views": indices,
            "seed": seed, "rank": rank,
            **{key: numbers[key] for key in ("grasp_type", "log_likelihood", "quality", "clearance")},
            **contact_summary(grasp),
            "result": outcome.result, "reason": outcome.reason, "lifted_height": outcome.lifted_height,
            "slip_translation": outcome.slip_translation, "slip_rotation": outcome.slip_rotation,
            "contacts_before_closure": outcome.contacts_before_closure,
            "displacement_before_closure": outcome.displacement_before_closure, "phases": phases,
            **({"lift_checks": list(checks)} if rank == 0 and checks else {})}


def cell(outcomes):
    """The first grasp's type and outcome (`lifted`, `dropped` …), with how many of the top lift when more."""
    if not outcomes:
        return "no grasp"
    first_grasp, first = outcomes[0][0], outcomes[0][1]
    text = "%s %s" % (first_grasp.grasp_type, first.result)
    if first.contacts_before_closure:
        text += " (%d early)" % first.contacts_before_closure
    if len(outcomes) > 1:
        text += ", %d/%d" % (sum(o.lifted for _, o, _ in outcomes), len(outcomes))
    return text


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--objects", nargs="+", default=list(PAPER14), help="paper object ids (default: all 14)")
    parser.add_argument("--complete-views", type=int, default=12,
                        help="views of the complete cloud, spread over the 34 (default 12)")
    parser.add_argument("--single-view", type=int, default=0, help="the view of the partial cloud (default 0)")
    parser.add_argument("--clouds", nargs="+", choices=("complete", "single"), default=["complete", "single"],
                        help="which clouds of each object to plan on (default both)")
    parser.add_argument("--top", type=int, default=1, help="grasps executed per cloud (default 1)")
    parser.add_argument("--seed", type=int, default=7, help="planning seed (default 7)")
    parser.add_argument("--planner", default="gaze.grasp.oneshot",
                        help="the grasp synthesizer's component id (default gaze.grasp.oneshot)")
    parser.add_argument("--config", default=None,
                        help='the planner\'s config as JSON (default {"profile": "fast"} for oneshot, {} otherwise)')
    parser.add_argument("--plugins", default=None, help="plugin folder (default: the standard search path)")
    parser.add_argument("--records", default=None,
                        help="append a JSON line per executed grasp to this file (module docstring)")
    args = parser.parse_args(argv)
    if args.config is None:
        args.config = '{"profile": "fast"}' if args.planner == "gaze.grasp.oneshot" else "{}"
    try:
        config = json.loads(args.config)
    except ValueError as e:
        print("grasp_table.py: error: --config is not JSON: %s" % e, file=sys.stderr)
        return 2
    hand = gaze.data_path(gaze.DEFAULT_HAND)
    complete_indices = spread(args.complete_views)
    try:
        records = open(args.records, "a", encoding="utf-8") if args.records else None
    except OSError as e:
        print("grasp_table.py: error: --records %s: %s" % (args.records, e.strerror), file=sys.stderr)
        return 2
    print("%s %s, seed %d\n" % (args.planner, args.config, args.seed))
    print("| object | complete (%d views) | grasps, s | single view %d | grasps, s |"
          % (len(complete_indices), args.single_view))
    print("|---|---|---|---|---|")
    lifted = {"complete": 0, "single": 0}

    accounts, checks = [], []
    with gaze.Context(load_default=not args.plugins, plugins=args.plugins, log=lift_log(accounts, checks),
                      log_level=gaze.LogSeverity.DEBUG if records else gaze.LogSeverity.WARNING) as ctx:
        views = gaze.hemisphere_views(centre=VIEW_CENTRE)
        for name in args.objects:
            scene = object_scene(name)
            row = [name]
            for key, indices in (("complete", complete_indices), ("single", [args.single_view])):
                if key not in args.clouds:
                    row += ["not planned", ""]
                    continue
                outcomes, count, seconds = trial(ctx, scene, hand, views, indices, args.top, args.seed,
                                                args.planner, config, accounts, checks)
                lifted[key] += bool(outcomes and outcomes[0][1].lifted)
                for rank, (grasp, outcome, account) in enumerate(outcomes if records else ()):
                    line = record_line((args.planner, config), name, key, indices, args.seed,
                                       rank, grasp, outcome, account, checks)
                    records.write(json.dumps(line) + "\n")
                    records.flush()
                    os.fsync(records.fileno())
                row += [cell(outcomes), "%d, %.1f" % (count, seconds)]
            print("| " + " | ".join(row) + " |", flush=True)
    if records:
        records.close()
    n = len(args.objects)
    names = {"complete": "complete", "single": "single view"}
    print("\ntop grasp lifted: " + ", ".join("%s %d/%d" % (names[k], lifted[k], n) for k in ("complete", "single")
                                             if k in args.clouds))
    return 0


if __name__ == "__main__":
    run(main, "grasp_table.py")
