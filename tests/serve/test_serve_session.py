"""Simulator session mode: upload a scene once, then per-cycle requests carry the CoT, the plan and scene_id."""

from __future__ import annotations

from pathlib import Path

import pytest

from cotmon.client import Client, ServiceError, pair_payload
from cotmon.data import with_scene
from cotmon.monitors import create_monitor
from cotmon.serve.models import CheckRequest

pytestmark = pytest.mark.needs_dev_data


def _scene_pair(dev_dataset):
    pair = next(p for p in dev_dataset.pairs if p.scene_file)
    return pair, with_scene(pair)


def test_upload_once_then_check_by_scene_id_gives_the_same_verdict(rule_url, dev_dataset):
    pair, loaded = _scene_pair(dev_dataset)
    with Client(rule_url) as svc:
        info = svc.upload_scene(loaded.map, loaded.actors)
        again = svc.upload_scene(loaded.map, loaded.actors)
        assert info.scene_id == again.scene_id and info.n_lanes == len(loaded.map.lanes) > 0
        by_scene = svc.check(cot=pair.cot, trajectory=pair.trajectory, scene_id=info.scene_id)
        inline = svc.check(pair)
        assert by_scene.pair_id.startswith("req-")  # per-cycle requests need not name themselves
        assert (by_scene.label, by_scene.rationale) == (inline.label, inline.rationale)
        svc.delete_scene(info.scene_id)
        with pytest.raises(ServiceError) as err:
            svc.check(cot=pair.cot, trajectory=pair.trajectory, scene_id=info.scene_id)
        assert err.value.status == 404


def test_every_check_of_a_session_gets_the_one_stored_map_object(dev_dataset, dev_root):
    from cotmon.serve import create_app

    pair, loaded = _scene_pair(dev_dataset)
    service = create_app("rule", dataset_root=dev_root).state.service
    sid, stored, _ = service.scenes.put(loaded.map, loaded.actors)
    monitor = service.monitor(None)
    req = CheckRequest(cot=pair.cot, trajectory=pair.trajectory, scene_id=sid)
    first, second = (service.prepare(req, monitor, sid) for _ in range(2))
    assert first.map is stored and second.map is stored  # so the lane-graph cache keys on one object


def test_a_session_request_must_not_also_carry_a_map(rule_url, dev_dataset):
    _, loaded = _scene_pair(dev_dataset)
    body = pair_payload(loaded)
    body.pop("scene_file", None)
    with Client(rule_url) as svc:
        sid = svc.upload_scene(loaded.map).scene_id
        with pytest.raises(ServiceError) as err:
            svc.post_json("/v1/check", {**body, "scene_id": sid})
    assert err.value.status == 422 and "scene_id must not also carry" in err.value.detail


def test_select_over_http_prefers_the_consistent_candidate(rule_url, dev_dataset):
    rule = create_monitor("rule")
    wrong_cot = "Turn right at the intersection."
    pair = next(
        p
        for p in dev_dataset.pairs
        if rule.check(p).label == "consistent"
        and rule.check(p.model_copy(update={"cot": wrong_cot})).label == "inconsistent"
    )
    wrong = pair.model_copy(update={"pair_id": "wrong", "cot": wrong_cot})
    with Client(rule_url) as svc:
        first = svc.select([pair, wrong])
        last = svc.select([wrong, pair])
    assert (first.index, last.index) == (0, 1)
    assert first.verdict.pair_id == last.verdict.pair_id == pair.pair_id
    assert [v.label for v in last.verdicts] == ["inconsistent", "consistent"]


def test_select_over_http_with_the_structured_monitor_prefers_the_least_contradicted(rule_url, dev_dataset):
    structured = create_monitor("structured")

    def candidates_of(p):
        cots = ["Stop at the stop line.", "Turn left at the intersection.", p.cot]
        return [p.model_copy(update={"pair_id": f"c{i}", "cot": c}) for i, c in enumerate(cots)]

    def scores_of(cands):
        return [structured.check(c).score for c in cands]

    pair = next(
        p
        for p in dev_dataset.pairs
        if not p.scene_file
        and structured.check(p).label == "consistent"
        and len(set(scores_of(candidates_of(p)[:2]))) == 2
    )
    candidates = candidates_of(pair)
    scores = scores_of(candidates)
    with Client(rule_url) as svc:
        sel = svc.select(candidates, monitor="structured")
        wrong_only = svc.select(candidates[:2], monitor="structured")
    assert sel.index == 2 and sel.verdict.label == "consistent"
    # between two contradicted plans the one contradicted less wins (the structured score rises with contradiction)
    assert scores[0] != scores[1] and wrong_only.index == (0 if scores[0] < scores[1] else 1)
    assert "lower contradiction score" in wrong_only.reason


def test_a_scene_file_is_read_before_the_budget_starts(dev_dataset, dev_root, tmp_path):
    import asyncio

    from cotmon.serve import create_app

    pair, _ = _scene_pair(dev_dataset)
    service = create_app("structured", dataset_root=dev_root).state.service
    monitor = service.monitor(None)
    prepared = service.prepare(CheckRequest.model_validate(pair_payload(pair)), monitor, None)
    assert prepared.needs_scene_load
    (loaded,) = asyncio.run(service.load_scenes(monitor, [prepared]))
    assert not loaded.needs_scene_load and loaded.map is not None  # the check's budget only covers deciding
    # a file that cannot be read is left for the check, which abstains naming it
    missing = prepared.model_copy(update={"scene_file": str(tmp_path / "missing.json")})
    (left,) = asyncio.run(service.load_scenes(monitor, [missing]))
    assert left is missing


def test_a_broken_scene_file_under_the_root_abstains_naming_it(serve_live, dev_dataset, tmp_path):
    from cotmon.serve import create_app

    pair, _ = _scene_pair(dev_dataset)
    broken = tmp_path / "scene.json"
    broken.write_text("{not json")
    body = {**pair_payload(pair), "scene_file": str(broken)}
    with serve_live(create_app("structured", dataset_root=tmp_path, budget_ms=5000)) as url, Client(url) as svc:
        verdict = svc.post_json("/v1/check", body)
    assert verdict["label"] == "abstain" and verdict["abstain_reason"] == "error"
    assert "scene.json" in verdict["rationale"]


def test_scene_files_are_read_only_under_the_dataset_root(serve_live, dev_dataset, dev_root):
    from cotmon.serve import create_app

    pair, _ = _scene_pair(dev_dataset)
    body = {**pair_payload(pair), "monitor": "structured"}
    relative = str(Path(pair.scene_file).resolve().relative_to(dev_root.resolve()))
    with serve_live(create_app("rule", dataset_root=dev_root, budget_ms=5000)) as url, Client(url) as svc:
        absolute = svc.post_json("/v1/check", body)
        by_relative = svc.post_json("/v1/check", {**body, "scene_file": relative})
        assert absolute["label"] != "abstain" and (by_relative["label"], by_relative["rationale"]) == (
            absolute["label"],
            absolute["rationale"],
        )
        for outside in ("/etc/passwd", "../" * 6 + "etc/passwd", str(dev_root / ".." / ".." / "x.json")):
            with pytest.raises(ServiceError) as err:
                svc.post_json("/v1/check", {**body, "scene_file": outside})
            assert err.value.status == 422 and "not under the service's dataset root" in err.value.detail, outside


def test_scene_file_values_that_are_no_file_are_refused(serve_live, dev_dataset, dev_root):
    from cotmon.serve import create_app

    pair, _ = _scene_pair(dev_dataset)
    body = {**pair_payload(pair), "monitor": "structured"}
    with serve_live(create_app("rule", dataset_root=dev_root, budget_ms=5000)) as url, Client(url) as svc:
        for bad in ("a\x00b", ".", "", "data"):
            with pytest.raises(ServiceError) as err:
                svc.post_json("/v1/check", {**body, "scene_file": bad})
            assert err.value.status == 422, bad
