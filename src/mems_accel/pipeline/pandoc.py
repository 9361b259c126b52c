"""The pinned pandoc, and the self-contained HTML page that the report and the notebooks share.

Any warning of pandoc (math it cannot convert, say) is an error, and no page may load anything
from the network: every page reads the same offline.
"""

import re
import subprocess
from pathlib import Path

# A script, style sheet or image fetched from elsewhere: the HTML must work offline.
REMOTE = re.compile(
    r"""<(?:script|link|img)[^>]+(?:src|href)=["']https?:[^"']*|!\[[^\]]*\]\(https?:[^)]*"""
)


# Inline math with the punctuation on either side of it, and the unit after it.  A browser may
# break a line on either side of inline math whatever the character there, a no-break space
# included (CSS Text 3, §5.1), so "(" would end a line and "," or ")" or "m" start one; a span
# that does not wrap holds them together.
PUNCTUATED_MATH = re.compile(
    r"(?P<before>[(\[“‘]*)(?P<math><math display=\"inline\".*?</math>)"
    r"(?P<after>(?:\u00a0[^\s<]+|[)\],.;:?!”’])*)",
    re.S,
)


class RenderError(RuntimeError):
    """Pandoc failed or warned, or a page would load a resource from the network."""


def run(args, text, cwd=None):
    """Run the pinned pandoc on `text`; any warning (e.g. unconvertible math) is an error."""
    import pypandoc

    proc = subprocess.run(
        [pypandoc.get_pandoc_path(), *args], input=text, capture_output=True, text=True, cwd=cwd
    )
    if proc.returncode != 0 or proc.stderr.strip():
        raise RenderError(f"pandoc {' '.join(args[:2])} failed or warned:\n{proc.stderr.strip()}")
    return proc.stdout


def html_page(markdown, css, options=(), resource_dir=None, where="the HTML"):
    """Markdown → one self-contained HTML page (text): MathML for math, images embedded,
    nothing fetched from the network; `options` are further pandoc options."""
    args = [
        "-f",
        "markdown",
        "-t",
        "html5",
        "--standalone",
        "--mathml",
        "--embed-resources",
        f"--css={Path(css).resolve()}",
        *options,
    ]
    _offline(markdown, where)  # before pandoc, which would try to fetch it
    page = run(args, markdown, cwd=resource_dir)
    _offline(page, where)
    return PUNCTUATED_MATH.sub(_unbroken, page)


def _unbroken(m):
    if not (m["before"] or m["after"]):
        return m[0]
    return f'<span style="white-space: nowrap">{m[0]}</span>'


def _offline(text, where):
    if found := REMOTE.search(text):
        raise RenderError(f"{where} would load a resource from the network: {found[0]}")
