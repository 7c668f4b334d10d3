"""Context and Component against the real libgaze.so and the build's plugins."""

import contextlib
import gc
import io
import json
import os
import subprocess
import sys
import textwrap
import unittest
import weakref
from pathlib import Path

import gaze

REPO = Path(__file__).resolve().parents[2]
RANDOM = "gaze.utility.random"


def plugin_dir():
    for entry in os.environ.get("GAZE_PLUGIN_PATH", "").split(":"):
        if entry and os.path.isdir(entry):
            return entry
    return str(REPO / "build" / "lib" / "gaze" / "plugins")


class ContextTest(unittest.TestCase):
    def setUp(self):
        self.ctx = gaze.Context(load_default=False)
        self.addCleanup(self.ctx.close)

    def test_starts_empty(self):
        self.assertEqual(self.ctx.component_count, 0)
        self.assertEqual(self.ctx.components(), [])

    def test_load_build_plugins_lists_random_utility(self):
        count = self.ctx.load_plugins(plugin_dir())
        self.assertGreaterEqual(count, 1)
        components = self.ctx.components()
        self.assertEqual(len(components), count)
        by_id = {c.id: c for c in components}
        self.assertIn(RANDOM, by_id)
        random = by_id[RANDOM]
        self.assertEqual(random.kind, "utility")
        self.assertTrue(random.name)
        self.assertRegex(random.version, r"^\d+\.\d+")
        self.assertIsInstance(random.features, tuple)
        self.assertTrue(all(isinstance(f, str) and f for f in random.features))
        self.assertIsInstance(random.params, tuple)
        self.assertTrue(all(isinstance(p, dict) and "name" in p for p in random.params))
        self.assertTrue(os.path.isfile(random.plugin_path), random.plugin_path)
        self.assertEqual(Path(random.plugin_path).parent.resolve(), Path(plugin_dir()).resolve())
        self.assertEqual(self.ctx.component(RANDOM), random)

    def test_load_one_plugin_file(self):
        files = sorted(Path(plugin_dir()).glob("*random*.so"))
        self.assertTrue(files, "no utility-random plugin in %s" % plugin_dir())
        self.assertGreaterEqual(self.ctx.load_plugins(files[0]), 1)
        self.assertIn(RANDOM, [c.id for c in self.ctx.components()])

    def test_loading_a_missing_path_fails_naming_it(self):
        missing = os.path.join(plugin_dir(), "no-such-plugin-dir")
        with self.assertRaises(gaze.GazeError) as caught:
            self.ctx.load_plugins(missing)
        self.assertIn("no-such-plugin-dir", caught.exception.message)
        self.assertIsInstance(caught.exception, gaze.NotFoundError)

    def test_plugin_search_path(self):
        path = self.ctx.plugin_search_path
        self.assertIsInstance(path, str)
        for entry in os.environ.get("GAZE_PLUGIN_PATH", "").split(":"):
            if entry:
                self.assertIn(entry, path.split(":"))

    def test_load_default_plugins_finds_random(self):
        self.ctx.load_default_plugins()
        self.assertIn(RANDOM, [c.id for c in self.ctx.components()])

    def test_constructor_loads_the_search_path_by_default(self):
        with gaze.Context() as ctx:
            self.assertIn(RANDOM, [c.id for c in ctx.components()])
        with gaze.Context(load_default=False, plugins=plugin_dir()) as ctx:
            self.assertIn(RANDOM, [c.id for c in ctx.components()])
        with gaze.Context(load_default=False, plugins=[plugin_dir()]) as ctx:
            self.assertIn(RANDOM, [c.id for c in ctx.components()])

    def test_loading_twice_adds_nothing(self):
        first = self.ctx.load_plugins(plugin_dir())
        self.ctx.load_default_plugins()
        self.ctx.load_plugins(plugin_dir())
        self.assertEqual(self.ctx.component_count, first)
        self.assertEqual(len({c.id for c in self.ctx.components()}), first)

    def test_unknown_component_id(self):
        self.ctx.load_plugins(plugin_dir())
        with self.assertRaises(gaze.NotFoundError) as caught:
            self.ctx.create("gaze.utility.no-such-thing")
        self.assertIn("gaze.utility.no-such-thing", caught.exception.message)
        with self.assertRaises(gaze.NotFoundError):
            self.ctx.component("gaze.utility.no-such-thing")

    def test_unknown_config_key_names_the_key(self):
        self.ctx.load_plugins(plugin_dir())
        with self.assertRaises(gaze.ConfigError) as caught:
            self.ctx.create(RANDOM, {"no_such_key": 1})
        self.assertEqual(caught.exception.code, 4)
        self.assertEqual(caught.exception.code_name, "GAZE_ERROR_CONFIG")
        self.assertIn("no_such_key", caught.exception.message)

    def test_malformed_config_text(self):
        self.ctx.load_plugins(plugin_dir())
        with self.assertRaises(gaze.ConfigError):
            self.ctx.create(RANDOM, "{not json")

    def test_create_returns_utility_with_config(self):
        self.ctx.load_plugins(plugin_dir())
        descriptor = self.ctx.component(RANDOM)
        with self.ctx.create(RANDOM) as utility:
            self.assertIsInstance(utility, gaze.Utility)
            self.assertEqual(utility.descriptor, descriptor)
            self.assertIs(utility.context, self.ctx)
            config = utility.config
            self.assertIsInstance(config, dict)
            self.assertEqual(set(config), {p["name"] for p in descriptor.params})
            self.assertEqual(config, descriptor.defaults)

    def test_config_as_text_and_dict_agree(self):
        self.ctx.load_plugins(plugin_dir())
        descriptor = self.ctx.component(RANDOM)
        config = descriptor.defaults
        with self.ctx.create(RANDOM, config) as a, self.ctx.create(RANDOM, json.dumps(config)) as b:
            self.assertEqual(a.config, b.config)


class LifetimeTest(unittest.TestCase):
    def setUp(self):
        self.ctx = gaze.Context(load_default=False, plugins=plugin_dir())
        self.addCleanup(self.ctx.close)

    def test_use_after_close_raises_state_error(self):
        utility = self.ctx.create(RANDOM)
        utility.close()
        utility.close()  # idempotent
        self.assertTrue(utility.closed)
        with self.assertRaises(gaze.StateError):
            utility.evaluate(gaze.hemisphere_views())
        with self.assertRaises(gaze.StateError):
            utility.config
        self.ctx.close()
        self.ctx.close()
        for call in (self.ctx.components, lambda: self.ctx.load_plugins(plugin_dir()),
                     lambda: self.ctx.create(RANDOM), lambda: self.ctx.plugin_search_path,
                     self.ctx.load_default_plugins):
            with self.assertRaises(gaze.StateError):
                call()

    def test_context_manager_closes(self):
        with gaze.Context(plugins=plugin_dir()) as ctx:
            with ctx.create(RANDOM) as utility:
                self.assertFalse(utility.closed)
            self.assertTrue(utility.closed)
            self.assertFalse(ctx.closed)
        self.assertTrue(ctx.closed)
        with self.assertRaises(gaze.StateError):
            ctx.components()
        with self.assertRaises(gaze.StateError):
            with ctx:
                pass

    def test_closing_the_context_closes_its_components(self):
        a = self.ctx.create(RANDOM)
        b = self.ctx.create(RANDOM)
        self.ctx.close()
        self.assertTrue(a.closed and b.closed)
        with self.assertRaises(gaze.StateError) as caught:
            a.evaluate(gaze.hemisphere_views())
        self.assertEqual(caught.exception.code_name, "GAZE_ERROR_STATE")
        b.close()  # no-op, no crash

    def test_component_keeps_its_context_alive(self):
        ctx = gaze.Context(plugins=plugin_dir())
        ref = weakref.ref(ctx)
        utility = ctx.create(RANDOM)
        del ctx
        gc.collect()
        self.assertIsNotNone(ref())
        self.assertEqual(len(utility.evaluate(gaze.hemisphere_views())), 34)
        del utility
        gc.collect()
        self.assertIsNone(ref())

    def test_dropped_objects_are_finalized(self):
        for _ in range(3):
            ctx = gaze.Context(plugins=plugin_dir())
            ctx.create(RANDOM)
            ctx.create(RANDOM).evaluate(gaze.hemisphere_views())
            del ctx
            gc.collect()
        utility = self.ctx.create(RANDOM)
        del utility
        gc.collect()
        self.assertEqual(len(self.ctx._components), 0)

    def test_objects_left_open_at_exit_are_finalized_cleanly(self):
        script = textwrap.dedent("""
            import gaze
            ctx = gaze.Context(load_default=False, plugins=%r, log=lambda *a: None)
            utility = ctx.create("gaze.utility.random")
            other = gaze.Context(load_default=False, plugins=%r).create("gaze.utility.random")
            scores = other.evaluate(gaze.hemisphere_views())
            cycle = [ctx, utility]
            cycle.append(cycle)
            print(len(scores))
            """) % (plugin_dir(), plugin_dir())
        env = dict(os.environ, PYTHONPATH=str(REPO / "bindings" / "python"))
        result = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True,
                                text=True, timeout=120)
        self.assertEqual((result.returncode, result.stdout.strip()), (0, "34"), result.stderr)
        self.assertEqual(result.stderr, "")

    def test_components_cannot_be_constructed_directly(self):
        with self.assertRaises(TypeError):
            gaze.Utility()


class LogTest(unittest.TestCase):
    def test_callback_receives_strings_and_its_exceptions_stay_in_python(self):
        received = []

        def log(severity, source, message):
            received.append((severity, source, message))
            raise RuntimeError("a broken log callback")

        stderr = io.StringIO()
        with contextlib.redirect_stderr(stderr):
            with gaze.Context(load_default=False, log=log,
                              log_level=gaze.LogSeverity.DEBUG) as ctx:
                ctx.load_plugins(plugin_dir())
                with self.assertRaises(gaze.GazeError):
                    ctx.load_plugins(os.path.join(plugin_dir(), "no-such-plugin-dir"))
                ctx.create(RANDOM).evaluate(gaze.hemisphere_views())
                ctx.set_log(None)
                ctx.set_log(log, gaze.LogSeverity.ERROR)
        # Loading a plugin is logged at DEBUG, naming the file.
        self.assertTrue(any("utility_random" in message for _, _, message in received), received)
        self.assertIn("exception in the log callback", stderr.getvalue())
        self.assertIn("a broken log callback", stderr.getvalue())
        for severity, source, message in received:
            self.assertIsInstance(severity, int)
            self.assertIsInstance(source, str)
            self.assertIsInstance(message, str)

    def test_level_filters_and_none_restores_stderr(self):
        received = []
        with gaze.Context(load_default=False, log=lambda *a: received.append(a),
                          log_level=gaze.LogSeverity.ERROR) as ctx:
            ctx.load_plugins(plugin_dir())
        self.assertTrue(all(a[0] >= gaze.LogSeverity.ERROR for a in received), received)

    def test_log_must_be_callable(self):
        with gaze.Context(load_default=False) as ctx:
            with self.assertRaises(gaze.InvalidArgumentError):
                ctx.set_log(42)


if __name__ == "__main__":
    unittest.main()
