import numpy as np

from prtar.sg import table


def test_disk_cache_returns_what_it_computed(tmp_path, monkeypatch):
    # reference: the same build with the cache switched off
    monkeypatch.setenv("PRTAR_CACHE", str(tmp_path))
    calls = []

    def f(theta, lam):
        calls.append(1)
        return np.cos(theta) * np.log1p(lam)

    args = (9, 5, (-1.0, 1.0), (0.0, 2.0), 0.3)
    first = table.build(f, *args)
    second = table.build(f, *args)
    assert len(calls) == 1 and len(list(tmp_path.glob("table-*.npz"))) == 1
    monkeypatch.setenv("PRTAR_CACHE", "off")
    fresh = table.build(f, *args)
    assert len(calls) == 2
    assert np.array_equal(first.values, second.values)
    assert np.array_equal(first.values, fresh.values)


def test_corrupt_cache_entry_is_rebuilt(tmp_path, monkeypatch):
    monkeypatch.setenv("PRTAR_CACHE", str(tmp_path))

    def f(theta, lam):
        return theta + 0 * lam

    args = (5, 3, (-1.0, 1.0), (0.0, 1.0), 0.5)
    good = table.build(f, *args).values
    (entry,) = tmp_path.glob("table-*.npz")
    entry.write_bytes(b"not a numpy file")
    assert np.array_equal(table.build(f, *args).values, good)
