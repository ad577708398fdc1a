"""The paths of a scene document that hold numbers, as error messages and study specs name them."""


def number_paths(node, prefix=""):
    """Every path of the document that holds a number (extension keys "x-…" left out)."""
    if isinstance(node, dict):
        for k, v in node.items():
            if not k.startswith("x-"):
                yield from number_paths(v, f"{prefix}.{k}" if prefix else k)
    elif isinstance(node, list):
        for k, v in enumerate(node):
            yield from number_paths(v, f"{prefix}[{k}]")
    elif isinstance(node, (int, float)) and not isinstance(node, bool):
        yield prefix
