"""An installed embedding stack that cannot embed (tokenizers 1.0 under wordllama) is one clear line at start-up,
before the demo writes or starts anything."""

import pytest
import wordllama
from typer.testing import CliRunner

from leapad_service.cli import app
from leapad_service.config import EmbeddingsSettings
from leapad_service.memory.encoders import EncoderError, WordLlamaEncoder, check_local_encoder


class _BrokenModel:
    def embed(self, texts):
        raise AttributeError("'tokenizers.Tokenizer' object has no attribute 'enable_padding'")


@pytest.fixture
def broken_tokenizers(monkeypatch):
    monkeypatch.setattr(wordllama.WordLlama, "load", classmethod(lambda cls, **kw: _BrokenModel()))


def test_an_encoder_that_cannot_embed_is_one_line_naming_the_packages_and_the_lock(broken_tokenizers):
    with pytest.raises(EncoderError) as err:
        WordLlamaEncoder()
    message = str(err.value)
    assert "\n" not in message
    assert "wordllama 0." in message and "tokenizers 0." in message  # the installed versions
    assert "enable_padding" in message and "pip install -r lock/run.txt" in message


def test_the_installed_stack_passes_the_check():
    check_local_encoder(EmbeddingsSettings(backend="wordllama"))


def test_the_demo_stops_before_it_starts_with_one_line(broken_tokenizers, tmp_path):
    result = CliRunner().invoke(app, ["demo", "--out", str(tmp_path / "demo"), "--no-cache"])
    assert result.exit_code == 2
    lines = [line for line in result.output.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: the installed embedding stack cannot embed"), lines
    assert not (tmp_path / "demo").exists()

