"""Loading the bundled text encoder must not reconfigure the host's logging (wordllama's import does)."""

import logging
import subprocess
import sys


def test_loading_the_encoder_leaves_the_hosts_logging_as_it_was():
    # a fresh interpreter: wordllama's import-time basicConfig acts only on its first import
    code = ("import logging; from leapad_service.memory.encoders import WordLlamaEncoder; WordLlamaEncoder(); "
            "root = logging.getLogger(); print(root.level, len(root.handlers))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == [str(logging.WARNING), "0"]
