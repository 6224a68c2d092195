"""The fixed Hypothesis profile of make test: derandomized (the same
examples on every run, so CI is reproducible) and bounded, so the whole
pytest run stays well under two minutes. NVIS_HYPOTHESIS_PROFILE=dev runs
more, random examples."""
import os
import sys
from pathlib import Path

from hypothesis import HealthCheck, settings

sys.path.insert(0, str(Path(__file__).resolve().parent))

settings.register_profile("ci", derandomize=True, database=None, max_examples=40, deadline=None, print_blob=True,
                          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much,
                                                 HealthCheck.data_too_large])
settings.register_profile("dev", max_examples=400, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
settings.load_profile(os.environ.get("NVIS_HYPOTHESIS_PROFILE", "ci"))
