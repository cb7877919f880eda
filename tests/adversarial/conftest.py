"""The adversarial corpus is run by ``tests/test_adversarial.py`` (once per session, with its own
soundness criteria), not item by item by the casteljau pytest plugin, whose exact-verdict
``expect`` semantics (and a second run of every claim) do not apply to it."""

collect_ignore_glob = ["*.claims.toml", "witness.py"]
