"""Loading libgaze.so: lookup, ABI check, the function table, status codes."""

import os
import pickle
import shutil
import subprocess
import sys
import tempfile
import textwrap
import unittest
from pathlib import Path

import gaze
from gaze import _lib, errors

REPO = Path(__file__).resolve().parents[2]
BINDINGS = REPO / "bindings" / "python"


def plugin_dir():
    for entry in os.environ.get("GAZE_PLUGIN_PATH", "").split(":"):
        if entry and os.path.isdir(entry):
            return entry
    return str(REPO / "build" / "lib" / "gaze" / "plugins")


def run_python(code, **env):
    environ = dict(os.environ)
    environ["PYTHONPATH"] = str(BINDINGS)
    environ.update(env)
    return subprocess.run([sys.executable, "-c", code], env=environ, capture_output=True,
                          text=True, timeout=120)


class LibraryTest(unittest.TestCase):
    def test_abi_version_matches_package(self):
        major, minor, patch = gaze.abi_version()
        self.assertEqual((major, minor), gaze.ABI_VERSION)
        self.assertEqual(gaze.ABI_VERSION, (0, 2))
        self.assertIsInstance(patch, int)

    def test_library_version_and_path(self):
        self.assertRegex(gaze.library_version(), r"^0\.2\.\d+")
        self.assertTrue(gaze.library_path())

    def test_every_function_of_the_table_is_declared(self):
        cdll = _lib.lib()
        for name, argtypes, restype, errcheck in _lib.FUNCTIONS:
            func = getattr(cdll, name)
            self.assertEqual(func.argtypes, argtypes, name)
            self.assertIs(func.restype, restype, name)

    def test_table_covers_every_function_of_the_header(self):
        header = (REPO / "capi" / "include" / "gaze" / "gaze.h").read_text()
        import re
        declared = set(re.findall(r"GAZE_API\s+[^;(]*?\b(gaze_\w+)\s*\(", header))
        self.assertTrue(declared)
        self.assertEqual(declared, {row[0] for row in _lib.FUNCTIONS})

    def test_status_names_agree_with_the_library(self):
        for code, name in errors.STATUS_NAMES.items():
            self.assertEqual(_lib.status_name(code), name)

    def test_last_error_is_text(self):
        self.assertIsInstance(_lib.last_error(), str)


class ErrorClassTest(unittest.TestCase):
    def test_one_class_per_status(self):
        expected = {
            1: gaze.InvalidArgumentError, 2: gaze.NotFoundError, 3: gaze.NotAvailableError,
            4: gaze.ConfigError, 5: gaze.AbiMismatchError, 6: gaze.PluginLoadError,
            7: gaze.PluginFaultError, 8: gaze.IoError, 9: gaze.StateError,
            10: gaze.OutOfMemoryError, 11: gaze.FailedError, 12: gaze.InternalError,
        }
        for code, cls in expected.items():
            error = errors.error_from_status(code, "why")
            self.assertIs(type(error), cls)
            self.assertIsInstance(error, gaze.GazeError)
            self.assertEqual((error.code, error.message, str(error)), (code, "why", "why"))
            self.assertEqual(error.code_name, errors.STATUS_NAMES[code])

    def test_errors_pickle_with_their_code(self):
        error = pickle.loads(pickle.dumps(gaze.ConfigError("bad key 'x'")))
        self.assertIsInstance(error, gaze.ConfigError)
        self.assertEqual((error.code, error.code_name, error.message),
                         (4, "GAZE_ERROR_CONFIG", "bad key 'x'"))


class LookupFailureTest(unittest.TestCase):
    """Each case runs in a fresh interpreter: the library is loaded once per process."""

    def test_missing_gaze_library_file(self):
        missing = os.path.join(tempfile.gettempdir(), "gaze-no-such-dir", "libgaze.so")
        result = run_python(textwrap.dedent("""
            import gaze
            try:
                gaze.Context()
            except ImportError as e:
                print(type(e).__name__, e)
            """), GAZE_LIBRARY=missing)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("LibraryError", result.stdout)
        self.assertIn(missing, result.stdout)
        self.assertIn("GAZE_LIBRARY", result.stdout)
        self.assertIn("cmake", result.stdout)

    def test_uncaught_missing_library_is_one_clear_error(self):
        missing = "/nonexistent/libgaze.so"
        result = run_python("import gaze; gaze.load_library()", GAZE_LIBRARY=missing)
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("gaze.errors.LibraryError: GAZE_LIBRARY=/nonexistent/libgaze.so",
                      result.stderr)

    def test_library_without_the_api_names_the_missing_symbol(self):
        # A plugin is a shared object that exports only gaze_plugin_entry.
        plugins = sorted(Path(plugin_dir()).glob("*.so"))
        if not plugins:
            self.skipTest("no plugin in %s" % plugin_dir())
        result = run_python(textwrap.dedent("""
            import gaze
            try:
                gaze.load_library()
            except gaze.LibraryError as e:
                print(e)
            """), GAZE_LIBRARY=str(plugins[0]))
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("gaze_abi_version", result.stdout)
        self.assertIn("ABI 0.2", result.stdout)

    @unittest.skipUnless(shutil.which("cc"), "needs a C compiler")
    def test_abi_mismatch_names_both_versions(self):
        with tempfile.TemporaryDirectory() as tmp:
            source = Path(tmp, "fake.c")
            source.write_text(textwrap.dedent("""
                #include <stdint.h>
                typedef struct { uint32_t major, minor, patch; } v_t;
                v_t gaze_abi_version(void) { v_t v = {0, 7, 3}; return v; }
                """))
            library = Path(tmp, "libgaze.so")
            env = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
            subprocess.run(["cc", "-shared", "-fPIC", "-o", str(library), str(source)],
                           check=True, capture_output=True, env=env)
            result = run_python(textwrap.dedent("""
                import gaze
                try:
                    gaze.load_library()
                except gaze.AbiMismatchError as e:
                    print(e.code_name, e)
                """), GAZE_LIBRARY=str(library))
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("GAZE_ERROR_ABI_MISMATCH", result.stdout)
        self.assertIn("0.7.3", result.stdout)
        self.assertIn("0.2", result.stdout)


if __name__ == "__main__":
    unittest.main()
