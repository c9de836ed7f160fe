"""The repository keeps the promises its README makes."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_readme_has_exactly_two_setup_commands_and_ci_runs_the_test_one():
    readme = (ROOT / "README.md").read_text()
    setup = re.search(r"## Set up\n(.*?)\n## ", readme, re.S).group(1)
    block = re.search(r"```bash\n(.*?)```", setup, re.S).group(1)
    commands = [line.split("#")[0].strip() for line in block.splitlines() if line.strip()]
    assert commands == ["bash tools/dev.sh book", "bash tools/dev.sh test"]
    ci = (ROOT / ".ci" / "run").read_text()
    assert "exec bash tools/dev.sh test" in ci


def test_every_chapter_in_the_toc_exists_and_every_notebook_is_listed():
    toc = (ROOT / "_toc.yml").read_text()
    listed = set(re.findall(r"file: (book/\S+)", toc)) | {re.search(r"root: (\S+)", toc).group(1)}
    on_disk = {str(p.relative_to(ROOT).with_suffix("")) for p in (ROOT / "book").glob("*.ipynb")}
    assert on_disk <= listed
    for doc in listed:
        assert any((ROOT / f"{doc}{ext}").exists() for ext in (".md", ".ipynb")), doc


def test_no_locally_served_js_in_a_top_level_static_folder():
    assert not (ROOT / "_static").exists()
