//! The script language: parser (precedence, literals, errors) and evaluator (types, values),
//! against BehaviorTree.CPP v4's `src/script_parser.cpp`, `src/script_tokenizer.cpp` and
//! `include/behaviortree_cpp/scripting/operators.hpp` (and its `tests/script_parser_test.cpp`).

use haul_engine::script::{self, EvalError};
use haul_engine::{Blackboard, PortType, Value};

fn shape(code: &str) -> String {
    script::parse(code)
        .map(|s| s.to_string())
        .unwrap_or_else(|e| format!("error {e}"))
}

fn bb() -> Blackboard {
    let mut bb = Blackboard::default();
    bb.define("x", PortType::Int, Some(Value::Int(3)));
    bb.define("y", PortType::Int, Some(Value::Int(5)));
    bb.define("f", PortType::Float, Some(Value::Float(1.5)));
    bb.define("s", PortType::String, Some(Value::Str("hello".into())));
    bb.define("ok", PortType::Bool, Some(Value::Bool(true)));
    bb.define("unset", PortType::Int, None);
    bb
}

fn run(code: &str) -> Result<Value, String> {
    let mut b = bb();
    let p = script::compile(code, &mut b, &[("RED", 1), ("BLUE", 3)]).map_err(|e| e.to_string())?;
    p.eval(&mut b).map_err(|e| e.message(&b))
}

fn compile_err(code: &str) -> script::ScriptError {
    let mut b = bb();
    match script::compile(code, &mut b, &[("RED", 1)]) {
        Ok(_) => panic!("`{code}` compiled"),
        Err(e) => e,
    }
}

/// Binding powers of `ScriptParser::leftBP` (script_parser.cpp): * / > + - .. > & > | ^ >
/// comparisons > && > || > ?: > assignment; prefix operators bind tightest.
#[test]
fn precedence_follows_bt_cpp_binding_powers() {
    assert_eq!(shape("1 + 2 * 3"), "(1 + (2 * 3))");
    assert_eq!(shape("1 - 2 - 3"), "((1 - 2) - 3)");
    assert_eq!(shape("a & b | c ^ d"), "(((a & b) | c) ^ d)");
    assert_eq!(shape("a | b & c"), "(a | (b & c))");
    assert_eq!(shape("a + 1 < b * 2"), "((a + 1) < (b * 2))");
    assert_eq!(shape("a < b && c || d"), "(((a < b) && c) || d)");
    assert_eq!(shape("!a == b"), "((!a) == b)");
    assert_eq!(shape("-x * 2"), "((-x) * 2)");
    assert_eq!(shape("a ? b : c ? d : e"), "(a ? b : (c ? d : e))");
    assert_eq!(
        shape("x := y > 3 ? 'a' : 'b'"),
        "(x := ((y > 3) ? 'a' : 'b'))"
    );
    assert_eq!(shape("a := b := 2"), "(a := (b := 2))");
    assert_eq!(shape("'a' .. 'b' .. 1"), "(('a' .. 'b') .. 1)");
    assert_eq!(shape("(1 + 2) * 3"), "((1 + 2) * 3)");
}

/// `parseChainedComparison`: `a < b < c` is one chain, not `(a < b) < c`.
#[test]
fn comparisons_chain() {
    assert_eq!(shape("1 < x < 5"), "(1 < x < 5)");
    assert_eq!(run("1 < x < 5"), Ok(Value::Bool(true)));
    assert_eq!(run("1 < y < 5"), Ok(Value::Bool(false)));
    assert_eq!(run("x == 3 == 3"), Ok(Value::Bool(true)));
}

/// `parseAll`: statements separated by optional `;`; the value is the last one's.
#[test]
fn statements_and_their_value() {
    assert_eq!(shape("a := 1; b := 2;; c"), "(a := 1); (b := 2); c");
    assert_eq!(run("a := 3; b := 5; a + b"), Ok(Value::Int(8)));
    assert_eq!(run("x += 1; x"), Ok(Value::Int(4)));
    assert_eq!(run("x -= 1; x *= 10; x"), Ok(Value::Int(20)));
    assert_eq!(run("f /= 2; f"), Ok(Value::Float(0.75)));
}

/// Literals of the tokenizer: ints, hex, reals with exponents, single-quoted strings, bools.
#[test]
fn literals() {
    assert_eq!(run("628"), Ok(Value::Int(628)));
    assert_eq!(run("-628"), Ok(Value::Int(-628)));
    assert_eq!(run("0x100"), Ok(Value::Int(256)));
    assert_eq!(run("0X100"), Ok(Value::Int(256)));
    assert_eq!(run("3.14e2"), Ok(Value::Float(314.0)));
    assert_eq!(run("3e-2"), Ok(Value::Float(0.03)));
    assert_eq!(run("'hello world '"), Ok(Value::Str("hello world ".into())));
    assert_eq!(run("true"), Ok(Value::Bool(true)));
    assert_eq!(run("65..'x'"), Ok(Value::Str("65x".into())));
}

/// `AnyTypes_Failing`: malformed numbers are syntax errors, located at the number.
#[test]
fn malformed_numbers_are_located_errors() {
    for (code, at) in [
        ("0X100g", 0),
        ("x + 0X100.", 4),
        ("3foo", 0),
        ("65.", 0),
        ("1 + 65.43foo", 4),
        ("0x", 0),
    ] {
        let e = script::parse(code).expect_err(code);
        assert_eq!(e.offset, at, "{code}: {e}");
        assert!(e.message.contains("invalid number"), "{code}: {e}");
    }
    assert!(
        script::parse("99999999999999999999")
            .unwrap_err()
            .message
            .contains("out of range")
    );
}

#[test]
fn syntax_errors_are_located() {
    let cases = [
        ("", 0, "empty"),
        ("x +", 3, "expected an operand"),
        ("(x + 1", 6, "expected `)`"),
        ("x > 1 ? 2", 9, "expected `:`"),
        ("'abc", 0, "unterminated string"),
        ("x $ 2", 2, "unexpected `$`"),
        ("; x", 0, "expected an operand"),
        ("x == == 1", 5, "expected an operand"),
        ("@", 0, "`@` is followed by a key name"),
        ("x % 2", 2, "unexpected `%` after `x`"),
        ("a := 2; x := 1 $", 15, "unexpected `$` after `x := 1`"),
    ];
    for (code, at, what) in cases {
        let e = script::parse(code).expect_err(code);
        assert_eq!(e.offset, at, "{code}: {e}");
        assert!(e.message.contains(what), "{code}: {e}");
    }
}

#[test]
fn deep_nesting_is_an_error_not_a_stack_overflow() {
    let code = format!("{}1{}", "(".repeat(10_000), ")".repeat(10_000));
    assert!(
        script::parse(&code)
            .unwrap_err()
            .message
            .contains("longer than")
    );
    let code = format!("{}1{}", "(".repeat(500), ")".repeat(500));
    assert!(
        script::parse(&code)
            .unwrap_err()
            .message
            .contains("nested too deeply")
    );
    let code = "!".repeat(1000) + "x";
    assert!(script::parse(&code).is_err());
}

/// `ExprBinaryArithmetic`: numbers, string `+`, `..` with numbers; ints stay ints here.
#[test]
fn arithmetic_values() {
    assert_eq!(run("y / 2"), Ok(Value::Float(2.5)));
    assert_eq!(run("y * 2"), Ok(Value::Int(10)));
    assert_eq!(run("y - x"), Ok(Value::Int(2)));
    assert_eq!(run("x + f"), Ok(Value::Float(4.5)));
    assert_eq!(run("y & x"), Ok(Value::Int(5 & 3)));
    assert_eq!(run("y | x"), Ok(Value::Int(5 | 3)));
    assert_eq!(run("y ^ x"), Ok(Value::Int(5 ^ 3)));
    assert_eq!(run("~x"), Ok(Value::Int(!3)));
    assert_eq!(
        run("s + ' ' + 'world'"),
        Ok(Value::Str("hello world".into()))
    );
    assert_eq!(run("s .. x"), Ok(Value::Str("hello3".into())));
    assert_eq!(run("x / 0"), Err("division by zero".into()));
    assert_eq!(
        run("z := 9223372036854775807; z + 1"),
        Err("int overflow".into())
    );
}

/// `ExprComparison` and `ExprIf`, logic ops on bools and numbers.
#[test]
fn comparisons_logic_and_ternary() {
    assert_eq!(run("x < y"), Ok(Value::Bool(true)));
    assert_eq!(run("y != x"), Ok(Value::Bool(true)));
    assert_eq!(run("'hello' < 'world'"), Ok(Value::Bool(true)));
    assert_eq!(run("s == 'hello'"), Ok(Value::Bool(true)));
    // IsSame: reals are equal within the float epsilon.
    assert_eq!(run("0.1 + 0.2 == 0.3"), Ok(Value::Bool(true)));
    assert_eq!(run("y == x ? 'T' : 'F'"), Ok(Value::Str("F".into())));
    assert_eq!(run("ok && x == 3"), Ok(Value::Bool(true)));
    assert_eq!(run("!ok || false"), Ok(Value::Bool(false)));
    assert_eq!(run("x && 0"), Ok(Value::Bool(false)));
    assert_eq!(run("-x < -2"), Ok(Value::Bool(true)));
}

/// `EnumsBasic`: registered enum names evaluate to their ints (looked up before keys).
#[test]
fn enums() {
    assert_eq!(run("c := BLUE; c == 3"), Ok(Value::Bool(true)));
    assert_eq!(run("RED + BLUE"), Ok(Value::Int(4)));
    assert!(compile_err("RED := 2").message.contains("enum value"));
}

/// Types are checked when the script is compiled, with the offset of the operator.
#[test]
fn type_errors_are_located() {
    let cases = [
        ("s - 1", 2, "`-` cannot combine a string and an int"),
        ("x > 's'", 2, "cannot compare an int with a string"),
        ("ok < true", 3, "does not order bools"),
        ("f & 1", 2, "needs two ints"),
        ("x := 1; x = 'a'", 10, "would store a string"),
        ("s ? 1 : 2", 2, "condition of `?:` is a string"),
        ("ok ? 1 : 'a'", 3, "branches of `?:`"),
        ("-s", 0, "negates a number"),
        ("nope + 1", 0, "unknown name `nope`"),
        ("3 = 4", 0, "must be a blackboard key"),
        ("x /= 2", 2, "would store a float"),
    ];
    for (code, at, what) in cases {
        let e = compile_err(code);
        assert_eq!(e.offset, at, "{code}: {e}");
        assert!(e.message.contains(what), "{code}: {e}");
    }
}

/// `NotInitializedComparison`: reading an unset key fails when the script runs.
#[test]
fn reading_an_unset_key_fails_at_run_time() {
    assert_eq!(
        run("unset > 0"),
        Err("blackboard key `unset` is read before it is written".into())
    );
    assert_eq!(
        run("unset += 1"),
        Err("blackboard key `unset` is read before it is written".into())
    );
    let mut b = bb();
    let p = script::compile("unset > 0", &mut b, &[]).unwrap();
    assert!(matches!(p.eval_bool(&mut b), Err(EvalError::Unset(_))));
}

/// An int stored into a float key becomes a float; assignments return the stored value.
#[test]
fn assignment_converts_int_into_float_keys() {
    assert_eq!(run("f = 2; f"), Ok(Value::Float(2.0)));
    assert_eq!(run("n := 2; n"), Ok(Value::Int(2)));
    let mut b = bb();
    let p = script::compile("x = y * 2", &mut b, &[]).unwrap();
    assert_eq!(p.eval(&mut b), Ok(Value::Int(10)));
    assert_eq!(b.get_by_name("x"), Some(&Value::Int(10)));
}

/// Typed operands take the evaluator's scalar path, untyped ones (keys created by `:=` on a
/// free-standing blackboard) the general one; both give the same values and errors.
#[test]
fn scalar_and_general_paths_agree() {
    for (code, want) in [
        ("u := 3; u * 2 + x > 8", Ok(Value::Bool(true))),
        ("u := 3; (x * 2 + 1 > 7) && u <= 3", Ok(Value::Bool(false))),
        ("u := 2.5; u + x", Ok(Value::Float(5.5))),
        ("u := 2; x - u - 1 == 0 ? f : -f", Ok(Value::Float(1.5))),
        ("u := 0; x / u", Err("division by zero".to_string())),
        (
            "u := 's'; ok && u",
            Err("expected a bool or a number".to_string()),
        ),
    ] {
        assert_eq!(run(code), want, "{code}");
    }
    let mut b = bb();
    // A float key may hold an int written by a port; the scalar path reads it as the int.
    b.define("g", PortType::Float, Some(Value::Int(2)));
    let p = script::compile("g * 2 == 4 && g / 4 == 0.5", &mut b, &[]).unwrap();
    assert_eq!(p.eval_bool(&mut b), Ok(true));
    assert_eq!(p.eval(&mut b), Ok(Value::Bool(true)));
}
