"""Test-suite settings shared by every file.

Under CI (the CI environment variable set, as `.ci/run` is run) hypothesis draws its
examples deterministically, so a submission's verdict does not depend on the draw; a
developer's run (no CI) explores new random examples each time.
"""
import os

from hypothesis import settings

settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")
