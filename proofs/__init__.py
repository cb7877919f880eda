"""The source documents: one package per document, one module per part of the text, each
module's ``CLAIMS`` in the order of the text (the engine is :mod:`casteljau.runner`)."""
