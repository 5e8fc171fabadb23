using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;

namespace GPUAnimBaker
{
    /// <summary>The kinds of value a JSON document holds.</summary>
    internal enum JsonKind
    {
        Null,
        Boolean,
        Number,
        String,
        Array,
        Object
    }

    /// <summary>
    /// One value of a parsed JSON document, with the line and column it starts at. Objects keep
    /// their keys in document order; numbers keep their text, so a reader can tell 2048 from 2048.5
    /// and see that 1e400 is not a finite double.
    /// </summary>
    internal sealed class JsonValue
    {
        public JsonKind Kind { get; internal set; }
        public int Line { get; internal set; }
        public int Column { get; internal set; }

        /// <summary>A string's value, a number's text, "true"/"false"/"null" for the others.</summary>
        public string Text { get; internal set; }

        /// <summary>An array's items.</summary>
        public List<JsonValue> Items { get; internal set; }

        /// <summary>An object's members, in document order.</summary>
        public List<KeyValuePair<string, JsonValue>> Members { get; internal set; }

        public bool Boolean => Kind == JsonKind.Boolean && Text == "true";

        /// <summary>The object member <paramref name="key"/>, or null.</summary>
        public JsonValue this[string key]
        {
            get
            {
                if (Members == null) return null;
                foreach (var member in Members)
                    if (member.Key == key) return member.Value;
                return null;
            }
        }

        /// <summary>The number as a double; infinity when it is beyond the double range.</summary>
        public double Number
        {
            get
            {
                if (double.TryParse(Text, NumberStyles.Float, CultureInfo.InvariantCulture, out var value)) return value;
                // Mono refuses a number beyond the double range (the grammar was checked when parsing).
                var e = Text.IndexOfAny(new[] { 'e', 'E' });
                if (e >= 0 && e + 1 < Text.Length && Text[e + 1] == '-') return 0.0;
                return Text.StartsWith("-") ? double.NegativeInfinity : double.PositiveInfinity;
            }
        }

        /// <summary>Whether the number is written as an integer (no fraction, no exponent).</summary>
        public bool IsIntegerText => Kind == JsonKind.Number && Text.IndexOfAny(new[] { '.', 'e', 'E' }) < 0;

        /// <summary>The value as the user wrote it, shortened, for messages: <c>"yes"</c>, <c>2048.5</c>, <c>an object</c>.</summary>
        public string Describe()
        {
            switch (Kind)
            {
                case JsonKind.String:
                    return "\"" + (Text.Length > 40 ? Text.Substring(0, 40) + "…" : Text) + "\"";
                case JsonKind.Array: return "an array";
                case JsonKind.Object: return "an object";
                default: return Text;
            }
        }
    }

    /// <summary>A document that is not JSON, with the line and column where reading stopped.</summary>
    internal sealed class JsonFormatException : Exception
    {
        public int Line { get; }
        public int Column { get; }

        public JsonFormatException(string message, int line, int column) : base(message)
        {
            Line = line;
            Column = column;
        }
    }

    /// <summary>
    /// A strict RFC 8259 reader that keeps positions. It exists because the core is engine-free
    /// and must run in Unity 2019.4 and under mono alike: JsonUtility needs the engine, and
    /// System.Text.Json and DataContractJsonSerializer are absent or cannot say where a document
    /// went wrong, which keys it has, or that a key appears twice. A UTF-8 byte-order mark at the
    /// start is skipped; comments and trailing commas are refused (JSON has neither).
    /// </summary>
    internal static class JsonReader
    {
        /// <summary>Deepest nesting accepted; deeper documents are refused rather than overflowing the stack.</summary>
        public const int MaxDepth = 64;

        public static JsonValue Parse(string text)
        {
            var parser = new Parser(text);
            parser.SkipSpace();
            var value = parser.ReadValue(0);
            parser.SkipSpace();
            if (!parser.AtEnd) throw parser.Error("unexpected text after the document");
            return value;
        }

        /// <summary>Decodes UTF-8 strictly (a byte-order mark is skipped) and parses.</summary>
        public static JsonValue Parse(byte[] utf8)
        {
            string text;
            try
            {
                text = new UTF8Encoding(false, true).GetString(utf8);
            }
            catch (ArgumentException)
            {
                throw new JsonFormatException("the file is not UTF-8 text", 1, 1);
            }
            return Parse(text);
        }

        sealed class Parser
        {
            readonly string text;
            int position, line = 1, lineStart;

            public Parser(string text)
            {
                this.text = text ?? "";
                if (this.text.Length > 0 && this.text[0] == '\uFEFF') position = lineStart = 1;
            }

            public bool AtEnd => position >= text.Length;

            int Column => position - lineStart + 1;

            public JsonFormatException Error(string message)
            {
                if (position + 1 < text.Length && text[position] == '/' && (text[position + 1] == '/' || text[position + 1] == '*'))
                    message = "JSON has no comments; remove the comment";
                return new JsonFormatException(message, line, Column);
            }

            public void SkipSpace()
            {
                while (position < text.Length)
                {
                    var c = text[position];
                    if (c == '\n')
                    {
                        line++;
                        lineStart = position + 1;
                    }
                    else if (c != ' ' && c != '\t' && c != '\r') break;
                    position++;
                }
            }

            public JsonValue ReadValue(int depth)
            {
                if (depth > MaxDepth) throw Error($"the document nests deeper than {MaxDepth} levels");
                if (AtEnd) throw Error(position == 0 || text.Trim('\uFEFF', ' ', '\t', '\r', '\n').Length == 0
                    ? "the file is empty" : "the document ends too early");
                var value = new JsonValue { Line = line, Column = Column };
                var c = text[position];
                switch (c)
                {
                    case '{':
                        ReadObject(value, depth);
                        break;
                    case '[':
                        ReadArray(value, depth);
                        break;
                    case '"':
                        value.Kind = JsonKind.String;
                        value.Text = ReadString();
                        break;
                    default:
                        if (char.IsLetter(c)) ReadWord(value);
                        else if (c == '-' || (c >= '0' && c <= '9')) ReadNumber(value);
                        else throw Error($"unexpected character '{c}'");
                        break;
                }
                return value;
            }

            void ReadObject(JsonValue value, int depth)
            {
                value.Kind = JsonKind.Object;
                value.Text = "object";
                value.Members = new List<KeyValuePair<string, JsonValue>>();
                var keys = new HashSet<string>(StringComparer.Ordinal);
                position++;
                SkipSpace();
                if (Peek('}')) return;
                while (true)
                {
                    SkipSpace();
                    if (AtEnd) throw Error("the document ends inside an object");
                    if (text[position] == '}') throw Error("a comma before '}'; remove the trailing comma");
                    if (text[position] != '"') throw Error("expected a key in double quotes");
                    int keyLine = line, keyColumn = Column;
                    var key = ReadString();
                    if (!keys.Add(key)) throw new JsonFormatException($"the key \"{key}\" appears twice in one object", keyLine, keyColumn);
                    SkipSpace();
                    if (!Peek(':')) throw Error("expected ':' after the key");
                    SkipSpace();
                    value.Members.Add(new KeyValuePair<string, JsonValue>(key, ReadValue(depth + 1)));
                    SkipSpace();
                    if (Peek('}')) return;
                    if (!Peek(',')) throw Error(AtEnd ? "the document ends inside an object" : "expected ',' or '}'");
                }
            }

            void ReadArray(JsonValue value, int depth)
            {
                value.Kind = JsonKind.Array;
                value.Text = "array";
                value.Items = new List<JsonValue>();
                position++;
                SkipSpace();
                if (Peek(']')) return;
                while (true)
                {
                    SkipSpace();
                    if (!AtEnd && text[position] == ']') throw Error("a comma before ']'; remove the trailing comma");
                    value.Items.Add(ReadValue(depth + 1));
                    SkipSpace();
                    if (Peek(']')) return;
                    if (!Peek(',')) throw Error(AtEnd ? "the document ends inside an array" : "expected ',' or ']'");
                }
            }

            bool Peek(char c)
            {
                if (position < text.Length && text[position] == c)
                {
                    position++;
                    return true;
                }
                return false;
            }

            void ReadWord(JsonValue value)
            {
                foreach (var word in new[] { "true", "false", "null" })
                {
                    if (string.CompareOrdinal(text, position, word, 0, word.Length) != 0) continue;
                    var end = position + word.Length;
                    if (end < text.Length && char.IsLetterOrDigit(text[end])) break;
                    value.Kind = word == "null" ? JsonKind.Null : JsonKind.Boolean;
                    value.Text = word;
                    position = end;
                    return;
                }
                var stop = position;
                while (stop < text.Length && char.IsLetterOrDigit(text[stop])) stop++;
                throw Error($"unexpected word '{text.Substring(position, stop - position)}'; strings need double quotes");
            }

            void ReadNumber(JsonValue value)
            {
                var start = position;
                if (text[position] == '-') position++;
                if (!Digit())
                    throw Error("a number needs a digit after '-'");
                if (text[position - 1] == '0' && position < text.Length && text[position] >= '0' && text[position] <= '9')
                {
                    position = start;
                    throw Error("a number cannot start with 0");
                }
                while (Digit()) { }
                if (Peek('.'))
                {
                    if (!Digit()) throw Error("a number needs a digit after '.'");
                    while (Digit()) { }
                }
                if (position < text.Length && (text[position] == 'e' || text[position] == 'E'))
                {
                    position++;
                    if (position < text.Length && (text[position] == '+' || text[position] == '-')) position++;
                    if (!Digit()) throw Error("a number needs a digit in its exponent");
                    while (Digit()) { }
                }
                value.Kind = JsonKind.Number;
                value.Text = text.Substring(start, position - start);
            }

            bool Digit()
            {
                if (position < text.Length && text[position] >= '0' && text[position] <= '9')
                {
                    position++;
                    return true;
                }
                return false;
            }

            string ReadString()
            {
                position++;
                var builder = new StringBuilder();
                while (true)
                {
                    if (AtEnd) throw Error("a string is not closed; add the closing '\"'");
                    var c = text[position++];
                    if (c == '"') return builder.ToString();
                    if (c < ' ')
                    {
                        position--;
                        throw Error("a string holds a line break or control character; write it as an escape such as \\n");
                    }
                    if (c != '\\')
                    {
                        builder.Append(c);
                        continue;
                    }
                    if (AtEnd) throw Error("a string is not closed; add the closing '\"'");
                    var e = text[position++];
                    switch (e)
                    {
                        case '"': builder.Append('"'); break;
                        case '\\': builder.Append('\\'); break;
                        case '/': builder.Append('/'); break;
                        case 'b': builder.Append('\b'); break;
                        case 'f': builder.Append('\f'); break;
                        case 'n': builder.Append('\n'); break;
                        case 'r': builder.Append('\r'); break;
                        case 't': builder.Append('\t'); break;
                        case 'u':
                            if (position + 4 > text.Length ||
                                !int.TryParse(text.Substring(position, 4), NumberStyles.AllowHexSpecifier, CultureInfo.InvariantCulture, out var code))
                                throw Error("\\u needs four hex digits");
                            builder.Append((char)code);
                            position += 4;
                            break;
                        default:
                            position -= 2;
                            throw Error($"unknown escape '\\{e}' in a string; write a backslash as \\\\");
                    }
                }
            }
        }
    }
}
