"""The check run-tests uses to tell whether .venv holds every pinned requirement."""

from pathlib import Path

from tools import pinned


def write(tmp_path: Path, name: str, text: str) -> Path:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def test_every_pin_of_the_file_and_its_includes_is_read(tmp_path):
    write(tmp_path, "inner.txt", "# emulator\npyserial==3.5\n")
    outer = write(tmp_path, "req.txt", "-r inner.txt\nmcap==1.6.0  # comment\n\nnumpy == 2.4.6\n")
    assert [(n, v) for n, v, _ in pinned.pins(outer)] == [("pyserial", "3.5"), ("mcap", "1.6.0"), ("numpy", "2.4.6")]


def test_missing_and_different_versions_are_reported_with_their_line(tmp_path):
    req = write(tmp_path, "req.txt", "mcap==1.6.0\nmcap-ros2-support==0.6.0\nnumpy==2.4.6\n")
    installed = {"mcap": "1.6.0", "numpy": "1.26.0"}
    found = pinned.problems(req, installed.get)
    assert found == [f"{req}:2: mcap-ros2-support==0.6.0 is not installed",
                     f"{req}:3: numpy==2.4.6 is pinned, 1.26.0 is installed"]


def test_an_environment_with_every_pin_has_no_problems(tmp_path):
    req = write(tmp_path, "req.txt", "typing_extensions==4.16.0\n")
    assert pinned.problems(req, lambda name: "4.16.0") == []


def test_an_unpinned_requirement_is_an_error(tmp_path):
    req = write(tmp_path, "req.txt", "numpy>=2\n")
    try:
        list(pinned.pins(req))
    except ValueError as e:
        assert "is not pinned as name==version" in str(e)
    else:
        raise AssertionError("an unpinned requirement was accepted")


def test_names_are_compared_in_their_normal_form():
    assert pinned.normalize("Mcap_ROS2.support") == pinned.normalize("mcap-ros2-support")


def test_the_projects_environment_meets_the_projects_pins():
    # run-tests installs .venv from these files and checks it with this module before the tests run
    root = Path(__file__).resolve().parents[2]
    assert pinned.problems(root / "requirements.txt") == []
