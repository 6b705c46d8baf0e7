"""A study on a Dask cluster equals the same study run here, bit for bit."""

from __future__ import annotations

import pytest

from airspring import study
from test_study import BOX, bits

distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as c:
            yield c


def test_a_latin_hypercube_study_on_a_local_cluster_equals_the_local_one(client):
    cases = study.latin_hypercube({**BOX, "terrain.omega_rad_s": (3.0, 12.0)}, 200, seed=12)
    cases["control.law"] = ["position", "approach"] * 100
    metrics = ["transmissibility", "transmissibility_maxmin", "sprung_response_hz", "steps", "steady_state"]
    here = study.run(cases, metrics, progress=False)
    there = study.run(cases, metrics, scheduler=client, progress=False)
    assert bits(there) == bits(here)
    # Other chunkings on the cluster too: one Rust call per chunk, gathered in order.
    assert bits(study.run(cases, metrics, scheduler=client, chunk_size=13, progress=False)) == bits(here)
    assert (there["error"].isna()).all()
