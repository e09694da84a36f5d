"""Progress reporting of long operations counts the work and leaves the numbers unchanged."""
import numpy as np

from handopt.evaluate import sweep_hand_length
from handopt.hands import get_hand
from handopt.manifold.frozen import load_default


class _Bar:
    def __init__(self, log, total, desc):
        self.log, self.total, self.desc, self.n, self.closed = log, total, desc, 0, False
        log.append(self)

    def update(self, k=1):
        self.n += k

    def close(self):
        self.closed = True


def test_hand_length_sweep_progress_counts_lengths_and_keeps_the_curve():
    fm = load_default()
    lengths = [0.15, 0.18, 0.21]
    log = []
    with_bar = sweep_hand_length(get_hand("michelangelo"), fm, lengths, progress=lambda t, d: _Bar(log, t, d))
    without = sweep_hand_length(get_hand("michelangelo"), fm, lengths)
    assert with_bar == without
    assert [(b.total, b.n, b.closed) for b in log] == [(3, 3, True)]
    assert "michelangelo" in log[0].desc
    assert np.isclose(with_bar[0], max(with_bar[2], key=lambda c: c[1])[0])
