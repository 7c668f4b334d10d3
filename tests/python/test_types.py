"""The ctypes structs match the C headers: every size and offset, as a C compiler sees them."""

import ctypes
import os
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

from gaze import _types as T

REPO = Path(__file__).resolve().parents[2]
INCLUDE = REPO / "capi" / "include"


def c_layout():
    """{"struct": size, "struct.field": offset} compiled from the real headers."""
    lines = ["#include <stddef.h>", "#include <stdio.h>", '#include "gaze/gaze.h"',
             "int main(void) {"]
    for name, cls in T.STRUCTS.items():
        lines.append('  printf("%s %%zu\\n", sizeof(%s));' % (name, name))
        for field, _ in cls._fields_:
            lines.append('  printf("%s.%s %%zu\\n", offsetof(%s, %s));'
                         % (name, field, name, field))
    lines += ["  return 0;", "}"]
    with tempfile.TemporaryDirectory() as tmp:
        source = Path(tmp, "layout.c")
        source.write_text("\n".join(lines) + "\n")
        exe = Path(tmp, "layout")
        env = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}  # ASan runs: not for cc
        subprocess.run(["cc", "-std=c11", "-Wall", "-Werror", "-I", str(INCLUDE), "-o", str(exe),
                        str(source)], check=True, capture_output=True, text=True, env=env)
        out = subprocess.run([str(exe)], check=True, capture_output=True, text=True,
                             env={}).stdout
    return {key: int(value) for key, value in (line.split() for line in out.splitlines())}


@unittest.skipUnless(shutil.which("cc"), "needs a C compiler")
class LayoutTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.layout = c_layout()

    def test_sizes(self):
        for name, struct in T.STRUCTS.items():
            with self.subTest(struct=name):
                self.assertEqual(ctypes.sizeof(struct), self.layout[name])

    def test_offsets(self):
        for name, struct in T.STRUCTS.items():
            for field, _ in struct._fields_:
                with self.subTest(field="%s.%s" % (name, field)):
                    self.assertEqual(getattr(struct, field).offset,
                                     self.layout["%s.%s" % (name, field)])


class QuaternionOrderTest(unittest.TestCase):
    def test_quaternion_is_x_y_z_w(self):
        self.assertEqual([f for f, _ in T.gaze_quat_t._fields_], ["x", "y", "z", "w"])


if __name__ == "__main__":
    unittest.main()
