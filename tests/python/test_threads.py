"""The GIL is released during runs: two runs on two Python threads overlap in time."""
import threading

import vsim
from conftest import QUARTER_CAR

# An ISO 8608 class C road at 20 m/s: some 10^5 solver steps, a few tenths of a second.
SCENARIO = {
    "name": "threads",
    "model": QUARTER_CAR,
    "duration": 3.0,
    "road": {"speed": 20, "iso8608": {"class": "C", "seed": 1}},
    "output": {"dt": 0.01, "signals": ["zs"]},
    "solver": {"rtol": 1e-10, "atol": 1e-12},
}


def test_two_runs_overlap():
    # r.started and r.finished are time.monotonic() taken inside the run, with the GIL
    # released: were it held, the second run could start only after the first finished.
    results = [None, None]
    errors = []

    def work(i):
        try:
            results[i] = vsim.run(SCENARIO)
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    a, b = results
    assert a.started < a.finished and b.started < b.finished
    assert max(a.started, b.started) < min(a.finished, b.finished), (a.started, a.finished,
                                                                     b.started, b.finished)
    assert (a["zs"] == b["zs"]).all()


def test_main_thread_runs_during_a_run():
    ticks = []
    done = threading.Event()
    box = {}

    def work():
        box["r"] = vsim.run(SCENARIO)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    import time
    while not done.is_set():
        ticks.append(time.monotonic())
        time.sleep(0.001)
    t.join()
    r = box["r"]
    assert r.finished - r.started > 0.01
    inside = [x for x in ticks if r.started < x < r.finished]
    assert inside, "the main thread never ran while the run held the GIL"
