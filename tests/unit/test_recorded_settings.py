"""What a run's results and a checkpoint record of the settings carries no secret: keys masked, and the
password of every URL (a PostgreSQL bank, a Redis queue, an endpoint) replaced."""

from pydantic import SecretStr

from leapad_service.config import Settings, mask_url, recorded_settings


def test_a_url_password_is_masked_and_other_urls_are_kept():
    assert mask_url("postgresql+psycopg://leapad:s3cret@db:5432/bank") == "postgresql+psycopg://leapad:***@db:5432/bank"
    assert mask_url("redis://:pw@127.0.0.1:6379/0") == "redis://:***@127.0.0.1:6379/0"
    assert mask_url("sqlite:////data/bank.db") == "sqlite:////data/bank.db"
    assert mask_url("http://127.0.0.1:8000/v1") == "http://127.0.0.1:8000/v1"


def test_the_recorded_settings_hold_no_secret():
    settings = Settings(memory={"url": "postgresql://u:hunter2@h/db"}, reflection={"redis_url": "redis://:pw2@r:1/0"},
                        analytic={"llm": {"api_key": SecretStr("sk-live-123")}})
    text = str(recorded_settings(settings))
    assert "hunter2" not in text and "pw2" not in text and "sk-live-123" not in text
    assert recorded_settings(settings)["memory"]["url"] == "postgresql://u:***@h/db"
