"""`leapad serve api` says where it listens and how to log in, and warns loudly when no key is configured."""

from pydantic import SecretStr

from leapad_service.cli.main import api_banner
from leapad_service.config import Settings


def _settings(**api) -> Settings:
    return Settings(api={k: SecretStr(v) if k.endswith("key") else v for k, v in api.items()})


def test_with_a_key_it_prints_the_url_and_how_to_log_in_and_never_the_key():
    lines = api_banner(_settings(api_key="s3cret-key"), "http://127.0.0.1:8100")
    assert lines[0].startswith("leapad API on http://127.0.0.1:8100")
    assert "http://127.0.0.1:8100/admin/login" in lines[1] and "X-API-Key" in lines[1]
    assert not any(line.startswith("WARNING") for line in lines)
    assert "s3cret-key" not in "\n".join(lines)


def test_without_a_key_it_warns_what_is_refused_and_how_to_start_it():
    (warning,) = [line for line in api_banner(_settings(), "http://h:1") if line.startswith("WARNING")]
    assert "every write is refused" in warning and "reads answer 403" in warning
    assert "LEAPAD_API__API_KEY=" in warning and "leapad serve api" in warning


def test_the_warning_says_how_reads_behave():
    public = api_banner(_settings(public_read=True), "http://h:1")[-1]
    assert "reads are public" in public
    read_key = api_banner(_settings(read_key="r"), "http://h:1")[-1]
    assert "reads answer 403 except with LEAPAD_API__READ_KEY" in read_key
