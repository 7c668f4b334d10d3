"""scripts/grasp_table.py end to end on one object: the real camera, planner and robot plugins, the
Markdown row and totals, and --records (a line per executed grasp, with the robot's phase account)."""

import contextlib
import io
import json
import os
import sys
import tempfile
import unittest

from scene_support import REPO, plugin_dir

sys.path.insert(0, str(REPO / "scripts"))
import grasp_table  # noqa: E402

PHASES = ["approach", "close", "squeeze", "hold", "lift", "hold_lifted"]


class GraspTableTest(unittest.TestCase):
    def run_table(self, *extra):
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            status = grasp_table.main(["--objects", "coke", "--complete-views", "2", "--plugins", plugin_dir(),
                                       *extra])
        self.assertEqual(status, 0)
        return out.getvalue()

    def run_with_records(self, *extra):
        """The table's text and the records it wrote to a fresh --records file."""
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "lifts.jsonl")
            text = self.run_table("--records", path, *extra)
            with open(path, encoding="utf-8") as f:
                return text, [json.loads(line) for line in f]

    def test_records_hold_every_executed_grasp_and_agree_with_the_table(self):
        text, records = self.run_with_records("--top", "2")
        row = next(line for line in text.splitlines() if line.startswith("| coke |"))
        cells = [c.strip() for c in row.strip("|").split("|")]
        self.assertEqual(len(records), 4, records)  # 2 clouds × the 2 best grasps
        for cloud, cell in (("complete", cells[1]), ("single", cells[3])):
            mine = [r for r in records if r["cloud"] == cloud]
            self.assertEqual([r["rank"] for r in mine], [0, 1])
            first = mine[0]
            # The table's cell is the first grasp's type and verdict, then how many of the two lift.
            self.assertTrue(cell.startswith("%s %s" % (first["grasp_type"], first["result"])), (cell, first))
            self.assertTrue(cell.endswith(", %d/2" % sum(r["result"] == "lifted" for r in mine)), (cell, mine))
            for r in mine:
                self.assertEqual((r["planner"], r["config"]), ("gaze.grasp.oneshot", {"profile": "fast"}))
                self.assertEqual(r["object"], "coke")
                self.assertNotIn("lift_checks", r)  # no check without the option
                self.assertEqual(r["seed"], 7)
                self.assertEqual(r["views"], [0] if cloud == "single" else [0, 17])
                self.assertGreater(r["links_in_contact"], 0)
                self.assertTrue(0.0 <= r["mean_normal_length"] <= 1.0 + 1e-9, r)
                self.assertEqual(r["result"] == "lifted", r["reason"] == "lifted", r)
                # The phase account, without the verdict the record already has, names each phase once.
                names = [part.split(":")[0] for part in r["phases"].split("; ")]
                self.assertEqual(names, PHASES, r["phases"])
        totals = text.strip().splitlines()[-1]
        lifted = [r for r in records if r["rank"] == 0 and r["result"] == "lifted"]
        self.assertEqual(totals, "top grasp lifted: complete %d/1, single view %d/1" % (
            sum(r["cloud"] == "complete" for r in lifted), sum(r["cloud"] == "single" for r in lifted)))

    def test_the_lift_checks_lines_go_with_the_first_grasps_record(self):
        _, records = self.run_with_records("--top", "2", "--config", '{"profile": "fast", "lift_check": 2}')
        for cloud in ("complete", "single"):
            first, second = [r for r in records if r["cloud"] == cloud]
            self.assertNotIn("lift_checks", second)
            checks = first["lift_checks"]
            # One line a grasp tried, in order, until one lifts its stand-in; each with its slip.
            self.assertTrue(1 <= len(checks) <= 2, checks)
            for i, line in enumerate(checks):
                self.assertTrue(line.startswith("lift check: grasp %d by score (" % i), line)
                self.assertRegex(line, r" \(slip \d+\.\d mm, \d+\.\d deg\)$")
            if len(checks) == 2:
                self.assertNotRegex(checks[0], r": lifted \(slip")

    def test_clouds_complete_plans_on_the_complete_cloud_only(self):
        text, records = self.run_with_records("--clouds", "complete")
        self.assertEqual([r["cloud"] for r in records], ["complete"])
        row = next(line for line in text.splitlines() if line.startswith("| coke |"))
        self.assertEqual([c.strip() for c in row.strip("|").split("|")][3], "not planned")
        self.assertEqual(text.strip().splitlines()[-1],
                         "top grasp lifted: complete %d/1" % (records[0]["result"] == "lifted"))

    def test_a_records_file_that_cannot_be_opened_is_named(self):
        err = io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            status = grasp_table.main(["--objects", "coke", "--records", "/nonexistent/dir/lifts.jsonl",
                                       "--plugins", plugin_dir()])
        self.assertEqual(status, 2)
        self.assertIn("--records /nonexistent/dir/lifts.jsonl: No such file or directory", err.getvalue())

    def test_a_config_that_is_not_json_is_named(self):
        err = io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            status = grasp_table.main(["--objects", "coke", "--config", "{profile: fast}", "--plugins", plugin_dir()])
        self.assertEqual(status, 2)
        self.assertIn("--config is not JSON", err.getvalue())

    def test_records_append_to_an_existing_file(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "lifts.jsonl")
            with open(path, "w", encoding="utf-8") as f:
                f.write('{"earlier": true}\n')
            self.run_table("--records", path)
            with open(path, encoding="utf-8") as f:
                lines = f.read().splitlines()
        self.assertEqual(json.loads(lines[0]), {"earlier": True})
        self.assertEqual([json.loads(line)["cloud"] for line in lines[1:]], ["complete", "single"])


if __name__ == "__main__":
    unittest.main()
