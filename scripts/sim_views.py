"""What the capture scripts share: the paper's 14 objects, the scene of one object on the table, the
34 candidate views around it, and whole-or-nothing file writes (standard library only)."""

import os

PAPER14 = ("bowl_small", "bucket", "chopsticks", "coke", "cup1", "dustpan", "glass2", "guttering",
           "jug", "mrmuscle", "mug1", "rennie", "stand2", "toothpaste")

#: where the candidate views look: 5 cm above the table at the object's foot
VIEW_CENTRE = (0.0, 0.0, 0.05)


def object_scene(name, seed=0, profile="nguyen2012"):
    """The gaze.scene/1 scene (docs/scene.md) of one paper object on the default table, seen by the
    camera with noise `profile`; gaze.camera.sim and gaze.robot.sim both take it as "scene"."""
    return {"object": {"id": name, "seed": seed}, "camera": {"profile": profile}}


def add_capture_arguments(parser):
    """The options every capture script takes: the object and its variation, the noise profile and
    seed, and how many of the 34 views."""
    parser.add_argument("--object", default="mug1", choices=PAPER14, help="paper object (default: %(default)s)")
    parser.add_argument("--object-seed", type=int, default=0, help="variation of the object (0: paper14)")
    parser.add_argument("--profile", default="nguyen2012", choices=("nguyen2012", "ideal"))
    parser.add_argument("--seed", type=int, default=0, help="noise seed of the first view (view i: seed + i)")
    parser.add_argument("--views", type=int, default=34, help="how many of the 34 views (default: all)")


def candidate_views(gaze, count=34):
    """The first `count` of the paper's 34 views (gaze.View, index 0..33) around VIEW_CENTRE."""
    return gaze.hemisphere_views(centre=VIEW_CENTRE)[:count]


def fsync_write(path, data):
    """Writes `data` to `path` and fsyncs it (no rename: for files inside a folder that is renamed
    into place as a whole)."""
    with open(path, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())


def atomic_write(path, data):
    """Writes `data` to `path` (a pathlib.Path) whole or not at all: a temporary file, fsync, rename."""
    tmp = path.with_name(path.name + ".tmp")
    fsync_write(tmp, data)
    os.replace(tmp, path)
