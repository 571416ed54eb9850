/* test_lex.c: the lexer on its own: the keyword table is sorted and complete for lookup,
 * tokens carry the right kind, value and position, comments nest, errors are tokens. */
#include "config.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "lex.h"

static Source make_source(const char *text)
{
    Source s = {0};
    s.name = "t.nsc";
    s.dir = ".";
    s.text = text;
    s.len = strlen(text);
    return s;
}

/* binary search in lex_keyword needs the table in strcmp order */
static void keyword_table_is_sorted_and_round_trips(void **state)
{
    (void)state;
    for (int k = KW_NONE + 1; k < KW_COUNT; k++) {
        const char *name = lex_keyword_name((Keyword)k);
        if (k > KW_NONE + 1)
            assert_true(strcmp(lex_keyword_name((Keyword)(k - 1)), name) < 0);
        assert_int_equal(lex_keyword(name, strlen(name)), k);
        /* a keyword is never also listed as a POV-Ray-only word */
        assert_false(lex_is_pov_only_word(name, strlen(name)));
    }
    assert_int_equal(lex_keyword("spheres", 7), KW_NONE);
    assert_int_equal(lex_keyword("spher", 5), KW_NONE);
    assert_int_equal(lex_keyword("sphere", 6), KW_SPHERE);
}

static void pov_only_words_are_recognised(void **state)
{
    (void)state;
    const char *pov[] = {"julia_fractal", "radiosity",       "xyz",    "rainbow",
                         "aoi",           "irid_wavelength", "photons"};
    for (size_t i = 0; i < sizeof pov / sizeof *pov; i++)
        assert_true(lex_is_pov_only_word(pov[i], strlen(pov[i])));
    assert_false(lex_is_pov_only_word("Cloud", 5));
    assert_false(lex_is_pov_only_word("variance", 8)); /* a media keyword of ours */
}

static void kinds_values_and_positions(void **state)
{
    (void)state;
    Source src = make_source("sphere {\n  <1, .5,2.5e-1>\t Foo_2 } \"a\\\"b\" facets");
    Lexer lx;
    lex_init(&lx, &src);
    struct {
        TokKind kind;
        int line, col;
        double num;
    } want[] = {
        {TK_KEYWORD, 1, 1, 0},      {TK_LBRACE, 1, 8, 0},     {TK_LT, 2, 3, 0},
        {TK_NUMBER, 2, 4, 1},       {TK_COMMA, 2, 5, 0},      {TK_NUMBER, 2, 7, 0.5},
        {TK_COMMA, 2, 9, 0},        {TK_NUMBER, 2, 10, 0.25}, {TK_GT, 2, 16, 0},
        {TK_IDENT, 2, 19, 0},       {TK_RBRACE, 2, 25, 0},    {TK_STRING, 2, 27, 0},
        {TK_UNSUPPORTED, 2, 34, 0}, {TK_EOF, 2, 40, 0},
    };
    for (size_t i = 0; i < sizeof want / sizeof *want; i++) {
        Token t = lex_next(&lx);
        assert_int_equal(t.kind, want[i].kind);
        assert_int_equal(t.line, want[i].line);
        assert_int_equal(t.col, want[i].col);
        if (t.kind == TK_NUMBER)
            assert_true(t.num == want[i].num);
        if (t.kind == TK_STRING)
            assert_string_equal(t.text, "a\"b");
        if (t.kind == TK_KEYWORD)
            assert_int_equal(t.kw, KW_SPHERE);
    }
}

static void operators(void **state)
{
    (void)state;
    Source src = make_source("<= >= != < > = ! & | ? : ^ + - * / . ; [ ] ( )");
    TokKind want[] = {TK_LE,       TK_GE,       TK_NE,     TK_LT,       TK_GT,    TK_EQ,
                      TK_BANG,     TK_AMP,      TK_BAR,    TK_QUESTION, TK_COLON, TK_CARET,
                      TK_PLUS,     TK_MINUS,    TK_STAR,   TK_SLASH,    TK_DOT,   TK_SEMI,
                      TK_LBRACKET, TK_RBRACKET, TK_LPAREN, TK_RPAREN,   TK_EOF};
    Lexer lx;
    lex_init(&lx, &src);
    for (size_t i = 0; i < sizeof want / sizeof *want; i++)
        assert_int_equal(lex_next(&lx).kind, want[i]);
}

static void comments_nest_and_lines_count(void **state)
{
    (void)state;
    Source src = make_source("// line\n/* a /* nested\n */ still */ x // tail\n  y");
    Lexer lx;
    lex_init(&lx, &src);
    Token t = lex_next(&lx);
    assert_int_equal(t.kind, TK_KEYWORD);
    assert_int_equal(t.kw, KW_X);
    assert_int_equal(t.line, 3);
    assert_int_equal(t.col, 14);
    t = lex_next(&lx);
    assert_int_equal(t.kw, KW_Y);
    assert_int_equal(t.line, 4);
    assert_int_equal(t.col, 3);
}

static void directives(void **state)
{
    (void)state;
    Source src = make_source("#declare # local #foo # /* c */\n declare #");
    Lexer lx;
    lex_init(&lx, &src);
    Token t = lex_next(&lx);
    assert_int_equal(t.kind, TK_DIRECTIVE);
    assert_int_equal(t.kw, KW_DECLARE);
    t = lex_next(&lx);
    assert_int_equal(t.kind, TK_DIRECTIVE);
    assert_int_equal(t.kw, KW_LOCAL);
    t = lex_next(&lx);
    assert_int_equal(t.kind, TK_DIRECTIVE);
    assert_int_equal(t.kw, KW_NONE);
    assert_int_equal(t.len, 4); /* #foo: a directive nullray does not know */
    t = lex_next(&lx);          /* '#', a comment, a newline, then the word: POV-Ray's too */
    assert_int_equal(t.kind, TK_DIRECTIVE);
    assert_int_equal(t.kw, KW_DECLARE);
    t = lex_next(&lx); /* a lone '#': a directive of one byte, which the parser ignores */
    assert_int_equal(t.kind, TK_DIRECTIVE);
    assert_int_equal(t.kw, KW_NONE);
    assert_int_equal(t.len, 1);
    assert_int_equal(lex_next(&lx).kind, TK_EOF);
}

static void errors_are_tokens(void **state)
{
    (void)state;
    const char *bad[] = {"\"open", "/* open", "1e+", "1.2.3", "3d", "@", "\x7f", "1e400"};
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        Source src = make_source(bad[i]);
        Lexer lx;
        lex_init(&lx, &src);
        Token t = lex_next(&lx);
        assert_int_equal(t.kind, TK_ERROR);
        assert_non_null(t.text);
        assert_true(strlen(t.text) > 0);
    }
}

static void empty_and_blank_input(void **state)
{
    (void)state;
    const char *inputs[] = {"", "   \n\t\r\n", "// only a comment"};
    for (size_t i = 0; i < 3; i++) {
        Source src = make_source(inputs[i]);
        Lexer lx;
        lex_init(&lx, &src);
        assert_int_equal(lex_next(&lx).kind, TK_EOF);
        assert_int_equal(lex_next(&lx).kind, TK_EOF); /* EOF is sticky */
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(keyword_table_is_sorted_and_round_trips),
        cmocka_unit_test(pov_only_words_are_recognised),
        cmocka_unit_test(kinds_values_and_positions),
        cmocka_unit_test(operators),
        cmocka_unit_test(comments_nest_and_lines_count),
        cmocka_unit_test(directives),
        cmocka_unit_test(errors_are_tokens),
        cmocka_unit_test(empty_and_blank_input),
    };
    return cmocka_run_group_tests_name("lex", tests, NULL, NULL);
}
