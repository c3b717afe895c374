"""Shared test helpers for refusals and small configs."""


def one_line_error(res, *words, status=2) -> str:
    """The one stderr line of a refused command (status ``status``, no traceback), which
    names every one of ``words``."""
    assert res.returncode == status, (res.returncode, res.stdout[-1500:], res.stderr[-1500:])
    assert "Traceback" not in res.stderr, res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1, res.stderr
    for w in words:
        assert w in lines[0], lines[0]
    return lines[0]


SMALL_EHL = ["dynamics.mesh_stiffness.source=rectangular", "dynamics.load_sharing=linear",
             "friction.model=ehl", "friction.table.slide_roll=[0.0, 0.5, 2.0]",
             "friction.table.entrainment_speed=[1.0, 4.0, 12.0]",
             "friction.table.load_per_width=[30000.0, 200000.0]",
             "friction.table.radius_points=2", "friction.table.path_points=21"]
"""Overrides of a quick EHL model: analytic stiffness, a 3 x 3 x 2 friction table."""
