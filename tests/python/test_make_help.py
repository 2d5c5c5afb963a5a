"""`make help` lists every target (README.md promises it): every .PHONY
target of the Makefile and of the build.mk fragments, and every target a
document tells the reader to run (`make bench-optimizers`, ...)."""
import re
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
MAKEFILES = [REPO / "Makefile", *sorted(REPO.glob("*/build.mk")), *sorted(REPO.glob("*/*/build.mk"))]
DOCS = [REPO / "README.md", *sorted((REPO / "doc").glob("*.md")), REPO / "bindings" / "python" / "README.md"]

# Targets help names otherwise.
NOT_LISTED = {"all"}      # `make` alone, listed as such


@pytest.fixture(scope="module")
def listed():
    if shutil.which("make") is None:
        pytest.skip("no make")
    out = subprocess.run(["make", "-s", "--no-print-directory", "-C", str(REPO), "help"],
                         capture_output=True, text=True, timeout=60).stdout
    return set(re.findall(r"^  make ([a-z][a-z-]*)", out, re.M))


def phony_targets():
    names = set()
    for mk in MAKEFILES:
        for line in mk.read_text().splitlines():
            if line.startswith(".PHONY:"):
                names.update(line.split(":", 1)[1].split())
    return names - NOT_LISTED


def documented_targets():
    """Targets in `make ...` commands of the docs (variables like BUILD=x skipped)."""
    names = set()
    for doc in DOCS:
        if not doc.exists():
            continue
        for cmd in re.findall(r"(?:`|^\s+)make((?: [^`\n#]*)?)", doc.read_text(), re.M):
            names.update(w for w in cmd.split() if re.fullmatch(r"[a-z][a-z-]*", w))
    return names


def test_every_phony_target_is_listed(listed):
    assert "bench-optimizers" in phony_targets()
    assert phony_targets() <= listed, sorted(phony_targets() - listed)


def test_every_target_a_document_names_is_listed(listed):
    documented = documented_targets()
    assert {"bench-optimizers", "test-python", "footprint"} <= documented
    assert documented <= listed, sorted(documented - listed)
