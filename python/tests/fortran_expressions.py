"""The expressions of a CONMIN problem file (reference/conmin-legacy/<case>/problem.json) as Python
functions with the legacy driver's Fortran arithmetic, so that a Python run reproduces the C++
loader's values to the last bit (tools/conmin_lab/include/conmin_lab/problem_expression.hpp):

* one IEEE operation per operator, left to right, in the order written (no folding);
* x^n with an integral n is gfortran -O0's x**n (libgcc's __powidf2: the right-to-left binary
  method, x^5 = x*((x*x)*(x*x))), and 1/x^|n| for n < 0; other exponents use pow;
* sqrt and log outside their domain give NaN (and log(0) -inf), as in C, instead of raising.

It reads the subset of muparser's syntax the problem files use: numbers, the variables, + - * / ^,
unary signs, parentheses, pi and the functions below. A unary sign directly in front of a power
is rejected because muparser and Python disagree on whether -x^2 is -(x^2) or (-x)^2.
"""

import ast
import math

MAX_EXPANDED_POWER = 1 << 30



def _c_sqrt(v):
    """C's sqrt (muparser's): NaN below 0 where math.sqrt raises."""
    return math.sqrt(v) if v >= 0 else math.nan


def _c_log(v):
    """C's log: -inf at 0, NaN below, where math.log raises."""
    return math.log(v) if v > 0 else (-math.inf if v == 0 else math.nan)


FUNCTIONS = {"sqrt": _c_sqrt, "sin": math.sin, "cos": math.cos, "tan": math.tan,
             "exp": math.exp, "log": _c_log, "ln": _c_log, "abs": abs}


def fortran_power(base, exponent):
    """x**n as gfortran -O0 computes it for an integer n (see the module docstring)."""
    if math.trunc(exponent) == exponent and abs(exponent) <= MAX_EXPANDED_POWER:
        n = int(exponent)
        if n == 0:
            return 1.0
        m = abs(n)
        result = base if m % 2 else 1.0
        m >>= 1
        while m:
            base = base * base
            if m % 2:
                result = result * base
            m >>= 1
        return result if n > 0 else 1.0 / result
    return math.pow(base, exponent)


_BINARY = {ast.Add: lambda a, b: a + b, ast.Sub: lambda a, b: a - b,
           ast.Mult: lambda a, b: a * b, ast.Div: lambda a, b: a / b, ast.Pow: fortran_power}


def compile_expression(text, names):
    """A function f(x) of the expression `text` over the variables `names` (x[i] is names[i])."""
    tree = ast.parse(text.replace("^", "**"), mode="eval").body
    index = {name: i for i, name in enumerate(names)}

    def build(node):
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
            value = float(node.value)
            return lambda x: value
        if isinstance(node, ast.Name):
            if node.id in index:
                i = index[node.id]
                return lambda x: float(x[i])
            if node.id == "pi":
                return lambda x: math.pi
            raise ValueError(f"{text!r}: unknown name {node.id!r}")
        if isinstance(node, ast.BinOp) and type(node.op) in _BINARY:
            op, left, right = _BINARY[type(node.op)], build(node.left), build(node.right)
            return lambda x: op(left(x), right(x))
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            if isinstance(node.operand, ast.BinOp) and isinstance(node.operand.op, ast.Pow):
                raise ValueError(f"{text!r}: a sign in front of a power is ambiguous; use parentheses")
            operand = build(node.operand)
            return (lambda x: -operand(x)) if isinstance(node.op, ast.USub) else operand
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                and node.func.id in FUNCTIONS and len(node.args) == 1 and not node.keywords):
            fn, arg = FUNCTIONS[node.func.id], build(node.args[0])
            return lambda x: fn(arg(x))
        raise ValueError(f"{text!r}: unsupported syntax {ast.dump(node)}")

    return build(tree)
