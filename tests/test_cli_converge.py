"""``ritzedu converge`` with the finite-element reference and error estimates (issue 6)."""

import json

from ritzedu.cli import main


def test_converge_with_fem_and_estimates(capsys, tmp_path):
    png = tmp_path / "dofs.png"
    code = main(["converge", "lee2002", "--basis", "piecewise-legendre", "--terms", "8:12:4", "--fem", "5,10",
                 "--estimate", "--reference", "piecewise-legendre:16", "--json", "--plot", str(png)])
    data = json.loads(capsys.readouterr().out)
    assert code == 0
    fem = data["fem"]
    assert fem["elements"] == [5, 10]
    # the FE mesh converges towards the Ritz reference: the finer mesh is closer on every column
    ref = fem["reference"]
    errors = [[abs(s / r - 1) for s, r in zip(run, ref)] for run in fem["critical_speeds"]]
    assert all(f < c for c, f in zip(*errors)) and max(errors[0]) < 0.05
    estimates = data["estimates"]["piecewise-legendre"]
    assert len(estimates) == 6 and all("error" in e for e in estimates)
    assert png.stat().st_size > 10_000


def test_converge_fem_bad_elements(capsys):
    code = main(["converge", "lee2002", "--fem", "five"])
    err = capsys.readouterr().err
    assert code == 2 and "--fem" in err and len(err.strip().splitlines()) == 1
