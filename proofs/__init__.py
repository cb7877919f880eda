"""The claim engine: claims, verdicts, strategies, the registry of documents and the command."""

__version__ = "0.1.0"
#: Bumped whenever a change to the engine can change a verdict (it keys the proof cache).
ENGINE_VERSION = "1"
