"""What the tools in this folder share: a refusal of bad input (exit 2) and a list of integers."""
import sys


def fail(message):
    """Refuses bad input: the sentence on stderr, exit code 2."""
    print(f"error: {message}", file=sys.stderr)
    sys.exit(2)


def numbers(text, what, positive=False):
    """The integers of a comma-separated option `--what`, refused with a sentence when malformed
    or empty (or, with positive, when one is below 1)."""
    try:
        values = [int(x) for x in text.split(",") if x.strip()]
    except ValueError:
        fail(f"--{what}: expected integers separated by commas, got '{text}'")
    if not values:
        fail(f"--{what}: expected at least one value")
    if positive and min(values) < 1:
        fail(f"--{what}: expected positive integers, got '{text}'")
    return values
