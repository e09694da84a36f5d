"""The documentation site (mkdocs.yml, docs/) and the README.

The site is built once per session with ``mkdocs build --strict`` into a temporary folder: a broken
link between pages or to an anchor, a page missing from the nav, a docstring mkdocstrings cannot
read, all fail the build. The built pages are then checked for what the generated references must
hold: every public name of ``handopt`` with its docstring, every command and option of the parser.
"""
from __future__ import annotations

import argparse
import dataclasses
import filecmp
import importlib.util
import inspect
import os
import re
import subprocess
import sys
from html import unescape
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest

import handopt
from handopt.cli import build_parser

ROOT = Path(__file__).resolve().parents[1]

# the README's two opening commands, as they stand: the main job and the test suite (.ci/run runs the second)
MAIN_COMMAND = ("python3 -m venv .venv && . .venv/bin/activate && pip install -q torch==2.13.0 && "
                "pip install -q -e . && handopt reproduce")
TEST_COMMAND = ("python3 -m venv .venv && . .venv/bin/activate && pip install -q torch==2.13.0 && "
                "pip install -q -e '.[test]' && python -m pytest")


def parser_commands(parser: argparse.ArgumentParser, prefix: str = "handopt"):
    """Every (command, its parser) of ``parser``, walked here independently of the docs hook."""
    out = []
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                out.append((f"{prefix} {name}", sub))
                out.extend(parser_commands(sub, f"{prefix} {name}"))
    return out


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    out = tmp_path_factory.mktemp("site")
    env = dict(os.environ, NO_MKDOCS_2_WARNING="1")
    r = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(out)], cwd=ROOT,
                       env=env, capture_output=True, text=True)
    assert r.returncode == 0, f"mkdocs build --strict failed:\n{r.stdout}\n{r.stderr}"
    assert "WARNING" not in r.stderr, r.stderr
    return out


def _ids(html: str) -> set[str]:
    return set(re.findall(r'\bid="([^"]+)"', html))


def _section(html: str, ident: str) -> str:
    """The HTML from the element with ``id=ident`` up to the next documented object's heading."""
    start = html.index(f'id="{ident}"')
    end_of_heading = html.index("</h", start)
    nxt = html.find('class="doc doc-heading"', end_of_heading)
    return html[start:nxt if nxt > 0 else len(html)]


@pytest.mark.slow
def test_api_reference_documents_every_public_name_with_its_docstring(site):
    html = (site / "reference" / "api" / "index.html").read_text()
    ids = _ids(html)
    # where each public name is defined: the facade, the errors module, the package itself
    expected = {name: f"handopt.api.{name}" for name in handopt.__all__}
    expected["HandoptError"] = "handopt.errors.HandoptError"
    expected["__version__"] = "handopt.__version__"
    assert set(expected) == set(handopt.__all__) and len(expected) == 7
    missing = [ident for ident in expected.values() if ident not in ids]
    assert not missing, f"not in the generated API reference: {missing}"
    for name, ident in expected.items():
        if name == "__version__":
            continue   # an attribute: described in the package docstring, rendered on the same page
        text = re.sub(r"<[^>]+>", " ", _section(html, ident).split('doc-contents', 1)[1])
        words = re.findall(r"[A-Za-z]{3,}", text)
        assert len(words) >= 5, f"{ident}: no docstring text in the API reference"
    assert "installed distribution" in html   # __version__'s description


@pytest.mark.slow
def test_cli_reference_holds_every_command_and_option_of_the_parser(site):
    html = (site / "reference" / "cli" / "index.html").read_text()
    ids = _ids(html)
    cmds = parser_commands(build_parser())
    names = {c for c, _ in cmds}
    assert {"handopt score", "handopt study run", "handopt manifold build", "handopt grasp-test"} <= names
    for command, sub in cmds:
        anchor = command.replace(" ", "-")
        assert anchor in ids, f"{command}: no section in the CLI reference"
        section = _section_by_heading(html, anchor)
        text = " ".join(unescape(re.sub(r"<[^>]+>", " ", section)).split())
        formatter = sub._get_formatter()
        for action in sub._actions:
            if isinstance(action, argparse._HelpAction):
                continue   # -h: the page's introduction names it once for all commands
            for flag in action.option_strings:
                assert f"<code>{flag}</code>" in section, f"{command}: option {flag} missing from its section"
            if action.help and action.help != argparse.SUPPRESS:
                words = " ".join(formatter._expand_help(action).replace("`", "").split()[:6])
                assert words in text, f"{command}: the help of {action.option_strings or action.dest} is missing"


def _section_by_heading(html: str, anchor: str) -> str:
    start = html.index(f'id="{anchor}"')
    nxt = re.compile(r"<h[1-4] id=").search(html, start + 1)
    return html[start:nxt.start() if nxt else len(html)]


class _Links(HTMLParser):
    def __init__(self):
        super().__init__()
        self.links: list[str] = []

    def handle_starttag(self, tag, attrs):
        for key, value in attrs:
            if key in ("href", "src") and value:
                self.links.append(value)


@pytest.mark.slow
def test_every_internal_link_of_the_built_site_resolves(site):
    pages = sorted(site.rglob("*.html"))
    assert len(pages) >= 30
    broken, checked = [], 0
    for page in pages:
        parser = _Links()
        parser.feed(page.read_text())
        for link in parser.links:
            parts = urlsplit(link)
            if parts.scheme or parts.netloc or not parts.path or link.startswith(("data:", "javascript:")):
                continue
            path = unquote(parts.path)   # 404.html links from the site's root, every other page relatively
            target = (site / path.lstrip("/") if path.startswith("/") else page.parent / path).resolve()
            if target.is_dir():
                target = target / "index.html"
            checked += 1
            if not target.is_file():
                broken.append(f"{page.relative_to(site)} -> {link}")
    assert checked > 500
    assert not broken, broken[:20]


@pytest.mark.slow
def test_the_pages_show_the_committed_figures_and_the_notebooks(site):
    sources = sorted(ROOT.glob("docs/**/*.md"))
    figures = set()
    for md in sources:
        figures |= set(re.findall(r"\((?:\.\./)*(results/[\w/.-]+\.png)\)", md.read_text()))
    assert len(figures) >= 20
    for rel in figures:
        assert (ROOT / rel).is_file(), f"{rel}: not in results/"
        assert filecmp.cmp(ROOT / rel, site / rel, shallow=False), f"{rel}: the site's copy differs"
    for nb in sorted(ROOT.glob("notebooks/*.ipynb")):
        page = (site / "notebooks" / nb.stem / "index.html").read_text()
        assert "data:image/png;base64," in page, f"{nb.name}: rendered without its committed figures"


def numpy_sections(doc: str) -> dict[str, list[str]]:
    """The sections of a NumPy-style docstring: {header: its lines}, a header being a line followed by a
    line of dashes as long as it (``Parameters`` / ``----------``)."""
    lines = inspect.cleandoc(doc or "").splitlines()
    heads = [i for i in range(len(lines) - 1)
             if lines[i].strip() and re.fullmatch(r"-{3,}", lines[i + 1].strip())
             and len(lines[i + 1].strip()) == len(lines[i].strip())]
    return {lines[i].strip(): lines[i + 2:(heads[k + 1] if k + 1 < len(heads) else len(lines))]
            for k, i in enumerate(heads)}


def documented_names(section: list[str]) -> set[str]:
    """The names a Parameters or Attributes section documents: its unindented lines (``name : type``,
    ``x, y : float``, ``**kwargs``), without the stars."""
    names = set()
    for line in section:
        if line.strip() and not line[0].isspace():
            names |= {n.strip().lstrip("*") for n in line.split(" : ", 1)[0].split(",")}
    return names


def numpy_docstring_problems(obj) -> list[str]:
    """What keeps ``obj``'s docstring from the NumPy style of the API reference: a dataclass needs an
    ``Attributes`` section naming every field; a function or another class a ``Parameters`` section
    naming every parameter of its signature (``*args``, ``**kwargs`` with or without their stars)."""
    doc = obj.__doc__ or ""
    sections = numpy_sections(doc)
    problems = []
    first = inspect.cleandoc(doc).splitlines()[:1]
    if not first or not first[0].strip() or first[0].strip() in sections:
        problems.append("no one-line summary")
    if dataclasses.is_dataclass(obj):
        if "Attributes" not in sections:
            return problems + ["no 'Attributes' section with a dashes line"]
        missing = [f.name for f in dataclasses.fields(obj) if f.name not in documented_names(sections["Attributes"])]
        return problems + [f"field {n!r} missing from 'Attributes'" for n in missing]
    if "Parameters" not in sections:
        return problems + ["no 'Parameters' section with a dashes line"]
    documented = documented_names(sections["Parameters"])
    params = [n for n in inspect.signature(obj).parameters if n != "self"]
    return problems + [f"parameter {n!r} missing from 'Parameters'" for n in params if n not in documented]


def test_public_api_docstrings_are_numpy_style_with_every_parameter():
    names = [n for n in handopt.__all__ if n != "__version__"]
    assert len(names) == 6
    problems = {n: p for n in names if (p := numpy_docstring_problems(getattr(handopt, n)))}
    assert not problems, problems


def test_the_numpy_docstring_check_finds_a_missing_parameter():
    def documented(a, b=1, *args, c, **kwargs):
        """One line.

        Parameters
        ----------
        a : int
            A.
        b, c : int
            B and C.
        *args
            More.
        **kwargs
            Options.
        """

    def one_missing(a, b):
        """One line.

        Parameters
        ----------
        a : int
            A; ``b`` is named here but not documented.
        """

    def no_dashes(a):
        """One line.

        Parameters
        a : int
        """

    assert numpy_docstring_problems(documented) == []
    assert numpy_docstring_problems(one_missing) == ["parameter 'b' missing from 'Parameters'"]
    assert numpy_docstring_problems(no_dashes) == ["no 'Parameters' section with a dashes line"]


def _hook():
    spec = importlib.util.spec_from_file_location("handopt_docs_hook", ROOT / "docs" / "hooks" / "handopt_docs.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_cli_page_generator_lists_every_command_once_in_parser_order():
    hook = _hook()
    text = hook.cli_markdown()
    headings = re.findall(r"^#{2,4} `(handopt [^`]+)`", text, flags=re.M)
    assert headings == [c for c, _ in parser_commands(build_parser())]
    # a default shows as the parser has it: dataset check's figure path
    assert "| `--figure` `FIGURE` | check: figure path | `results/human_realism.png` |" in text


def test_readme_fits_on_a_few_screens_and_opens_with_the_two_commands():
    text = (ROOT / "README.md").read_text()
    assert len(text.splitlines()) <= 250
    blocks = re.findall(r"```bash\n(.+?)\n```", text, flags=re.S)
    assert blocks[:2] == [MAIN_COMMAND, TEST_COMMAND]
    assert text.index("```bash") < 400


def test_readme_links_into_the_docs_resolve():
    text = (ROOT / "README.md").read_text()
    links = re.findall(r"\]\(((?:docs|notebooks|results)/[^)#]+)(?:#[^)]*)?\)", text)
    links += re.findall(r'src="((?:results)/[^"]+)"', text)
    assert len(links) >= 30
    missing = [link for link in links if not (ROOT / link).is_file()]
    assert not missing, missing
