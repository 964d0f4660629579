import json
import math
import shutil
import subprocess
import sys

import matplotlib.pyplot as plt
import pytest

from tools import foxglove, import_carmen, plot, recording
from tools.tests.conftest import REPO

PNG = b"\x89PNG\r\n\x1a\n"


def cylinder_scan(k=0):
    """A wall 3 m ahead with a 0.15 m cylinder 1.5 m ahead, LMS200 geometry."""
    step = math.radians(0.5)
    ranges, states = [], []
    for i in range(361):
        a = -math.pi / 2 + i * step
        r = 3.0 / math.cos(a) if math.cos(a) > 0.2 else 0
        # ray-circle intersection, centre (1.5, 0), radius 0.15
        b = 1.5 * math.cos(a)
        disc = b * b - (1.5 ** 2 - 0.15 ** 2)
        if disc >= 0 and b > 0:
            r = min(r, b - math.sqrt(disc)) if r else b - math.sqrt(disc)
        ranges.append(int(round(r * 1000)))
        states.append("VALID" if r > 0 else "NO_ECHO")
    return foxglove.Scan(1_000_000_000 + k, -math.pi / 2, step, ranges, states, scan_counter=k)


def test_the_scan_figure_isolates_the_cylinder_as_a_segment(tmp_path):
    fig, segs = plot.scan_figure(cylinder_scan())
    out = tmp_path / "scan.png"
    fig.savefig(out)
    assert out.read_bytes().startswith(PNG)
    # the cylinder subtends 2 * asin(0.15 / 1.5) = 11.5 deg: about 23 readings at 0.5 deg, around index 180
    cyl = [s for s in segs if s[0] <= 180 <= s[1]]
    assert len(cyl) == 1 and 21 <= cyl[0][1] - cyl[0][0] + 1 <= 25


def write_run(path):
    with recording.RecordingWriter(path) as w:
        for k in range(10):
            t = 1_000_000_000 + k * 200_000_000
            w.transform("robot/pose", t, foxglove.Transform(t, "world", "base_link", foxglove.Pose(100.0 * k, 0, 0)))
            w.scan("laser/scan", t, cylinder_scan(k))
        scene = {"deletions": [], "entities": [{"frame_id": "world", "id": "object-0", "metadata": [],
                 "cylinders": [{"pose": {"position": {"x": 1.5, "y": 0, "z": 0.25}}, "size": {"x": 0.3, "y": 0.3,
                                                                                             "z": 0.5}}]}]}
        ch = w.channel("objects/vectors", foxglove.SCENE_UPDATE, {"type": "object"})
        w.write(ch, 2_000_000_000, json.dumps(scene).encode())
        ch = w.channel("landmarks/object-0", "edu.robotics.framework.data.MapLandmark", {"type": "object"})
        w.write(ch, 2_100_000_000, json.dumps({"id": "object-0", "x_m": 1.5, "y_m": 0.0, "radius_m": 0.15,
                                               "label": "cylinder", "visited_nanos": 5}).encode())


def test_a_run_is_read_with_its_trajectory_objects_and_landmarks(tmp_path):
    path = tmp_path / "run.mcap"
    write_run(path)
    run = recording.read_run(path)
    assert len(run.scans) == 10 and len(run.poses) == 10
    assert run.objects[0][1][0].radius_m == 0.15
    assert run.landmarks == {"object-0": (1.5, 0.0, 0.15)}
    out = tmp_path / "run.png"
    plot.run_figure(run).savefig(out)
    assert out.read_bytes().startswith(PNG)


def test_plot_commands_write_pngs_and_reject_a_bad_index(carmen_log, tmp_path):
    mcap = tmp_path / "run.mcap"
    import_carmen.convert(carmen_log, mcap)
    for args in (["scan", str(mcap), str(tmp_path / "s.png"), "--index", "-1"],
                 ["run", str(mcap), str(tmp_path / "r.png"), "--every", "1"]):
        r = subprocess.run([sys.executable, "-m", "tools", "plot", *args], cwd=REPO, capture_output=True, text=True,
                           timeout=60)
        assert r.returncode == 0, r.stderr
    assert (tmp_path / "s.png").read_bytes().startswith(PNG)
    assert (tmp_path / "r.png").read_bytes().startswith(PNG)
    r = subprocess.run([sys.executable, "-m", "tools", "plot", "scan", str(mcap), str(tmp_path / "x.png"),
                        "--index", "9"], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert r.returncode == 1 and "outside 0..4" in r.stderr


def cylinder_log(tmp_path, scans=3):
    """A CARMEN log whose FLASER scans show the 0.15 m cylinder 1.5 m ahead of a wall; two readings
    have no return (81.91 m)."""
    from tools.tests.conftest import flaser_line
    lines = []
    for k in range(scans):
        r = [v / 1000 for v in cylinder_scan(k).ranges_mm]
        r = [v if v > 0 else 81.91 for v in r]
        r[5] = r[6] = 81.91
        lines.append(flaser_line(r, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), 100.0 + 0.2 * k))
    path = tmp_path / "cyl.log"
    path.write_text("\n".join(lines) + "\n")
    return path


def test_a_carmen_log_is_plotted_directly_with_its_line_number(tmp_path):
    log = cylinder_log(tmp_path)
    out = tmp_path / "scan.png"
    r = subprocess.run([sys.executable, "-m", "tools", "plot", "scan", str(log), str(out), "--index", "1",
                        "--detector", "numpy"], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert out.read_bytes().startswith(PNG)
    assert "line 2" in r.stdout


def test_readings_without_a_distance_are_marked_along_the_top_not_at_zero(tmp_path):
    line, scan = plot.carmen_scans(cylinder_log(tmp_path))[0]
    assert not scan.valid(5) and not scan.valid(6)
    fig, _ = plot.scan_figure(scan)
    ax1 = fig.axes[0]
    marks = [ln for ln in ax1.get_lines() if ln.get_label() == "no distance"]
    assert len(marks) == 1
    assert list(marks[0].get_xdata()) == [i for i in range(len(scan.ranges_mm)) if not scan.valid(i)]
    # y in axes coordinates (the top edge), not a range of 0 m in data coordinates
    assert marks[0].get_transform() != ax1.transData
    assert all(y > 0.9 for y in marks[0].get_ydata())
    range_line = [ln for ln in ax1.get_lines() if ln.get_label() == "range"][0]
    ys = range_line.get_ydata()
    assert math.isnan(ys[5]) and math.isnan(ys[6])


def test_a_breakpoint_beyond_the_second_derivative_axis_is_drawn_at_its_edge():
    scan = cylinder_scan()
    fig, segs = plot.scan_figure(scan)
    ax2 = fig.axes[1]
    low, high = ax2.get_ylim()
    edge = [ln for ln in ax2.get_lines() if ln.get_marker() in ("^", "v") and len(ln.get_xdata())]
    assert edge, "the cylinder's jumps run off the axis: their breakpoints must stay visible"
    for ln in edge:
        for y in ln.get_ydata():
            assert low < y < high
            assert abs(y) > 0.9 * high
    # every segment end is drawn once, inside or at the edge
    drawn = sum(len(ln.get_xdata()) for ln in ax2.get_lines() if ln.get_marker() in ("o", "^", "v"))
    assert drawn == 2 * len(segs)


def test_detected_objects_are_marked_in_the_range_image_and_the_top_view():
    scan = cylinder_scan()
    det = plot.Detection([169, 191], [(0, 168), (169, 191), (192, 360)],
                         [{"x_m": 1.5, "y_m": 0.0, "radius_m": 0.15, "first_beam": 169, "last_beam": 191,
                           "partly_hidden": False}], "test")
    fig, _ = plot.scan_figure(scan, detection=det)
    ax1, _, ax3 = fig.axes
    spans = [p for p in ax1.patches if p.get_label() == "detected object"]
    assert len(spans) == 1
    circles = [p for p in ax3.patches if isinstance(p, plt.Circle)]
    assert len(circles) == 1 and circles[0].center == (1.5, 0.0) and circles[0].radius == 0.15


def test_the_java_detector_finds_the_cylinder_of_a_carmen_log(tmp_path):
    jar = plot.find_robot_jar()
    if jar is None or shutil.which("java") is None:
        pytest.skip("no robot.jar (mvn -q -DskipTests package) or no java: the Java detector path is untested")
    log = cylinder_log(tmp_path)
    out = tmp_path / "scan.png"
    r = subprocess.run([sys.executable, "-m", "tools", "plot", "scan", str(log), str(out), "--detector", "java",
                        "--robot-jar", str(jar)], cwd=REPO, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "1 objects" in r.stdout, r.stdout
    assert out.read_bytes().startswith(PNG)
