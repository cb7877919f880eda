"""The runner: the engine that runs claims through the strategies and the kernel, the proof
cache, the registry of documents, regression against a baseline, the mutation self-test, the
``casteljau`` command, the claim-file language (:mod:`.lang`) and the pytest plugin."""

__version__ = "0.1.0"
#: Bumped whenever a change to the engine can change a verdict (it keys the proof cache).
ENGINE_VERSION = "1"
