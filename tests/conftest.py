import os

import pytest
from hypothesis import HealthCheck, Phase, settings

# CI runs derandomized so a red build is reproducible; locally use HYPOTHESIS_PROFILE=dev.
settings.register_profile(
    "ci",
    derandomize=True,
    max_examples=150,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile("dev", max_examples=500, deadline=None)
# Mutation testing (docs/testing.md, `--hypothesis-profile=mutation`): the CI examples,
# but a failure is reported as found, without shrinking it to a minimal example.
settings.register_profile(
    "mutation",
    parent=settings.get_profile("ci"),
    phases=[Phase.explicit, Phase.reuse, Phase.generate],
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


@pytest.fixture(autouse=True)
def _forget_claims_of_yours():
    """A claim a test (or a doctest) registers is gone after it: every claim of yours
    applies to every trace, so it would change what later tests replay."""
    from verify.claims.breaks import EVENTUAL
    from verify.claims.properties import PROPERTIES
    from verify.claims.registry import USER_CLAIMS

    before = (dict(USER_CLAIMS), dict(PROPERTIES), set(EVENTUAL))
    yield
    for store, saved in zip((USER_CLAIMS, PROPERTIES, EVENTUAL), before, strict=True):
        store.clear()
        store.update(saved)
