//! Just enough JSON for one line of a JSON-lines file: objects, arrays, numbers, strings,
//! `true`, `false`, `null`. Numbers are kept as written.

#[derive(Debug)]
pub enum Value {
    Object(Vec<(String, Value)>),
    Array(Vec<Value>),
    /// A number or string, as text.
    Text(String),
    Other(&'static str),
}

pub fn parse(line: &str) -> Result<Value, String> {
    let mut p = Parser {
        s: line.as_bytes(),
        i: 0,
        depth: 0,
    };
    let v = p.value()?;
    p.ws();
    if p.i != p.s.len() {
        return Err(format!(
            "unexpected text after the JSON value at character {}",
            p.i + 1
        ));
    }
    Ok(v)
}

/// `(key path, value text)` in order: nested keys joined with `.`, array items by index.
pub fn flatten(v: &Value, prefix: String, out: &mut Vec<(String, String)>) {
    let join = |k: &str| {
        if prefix.is_empty() {
            k.to_owned()
        } else {
            format!("{prefix}.{k}")
        }
    };
    match v {
        Value::Object(items) => {
            for (k, v) in items {
                flatten(v, join(k), out);
            }
        }
        Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                flatten(v, join(&i.to_string()), out);
            }
        }
        Value::Text(t) => out.push((prefix, t.clone())),
        Value::Other(t) => out.push((prefix, (*t).to_owned())),
    }
}

struct Parser<'a> {
    s: &'a [u8],
    i: usize,
    depth: usize,
}

impl Parser<'_> {
    fn ws(&mut self) {
        while self.s.get(self.i).is_some_and(u8::is_ascii_whitespace) {
            self.i += 1;
        }
    }

    fn expected(&self, what: &str) -> String {
        format!(
            "expected {what} at character {} of the JSON line",
            self.i + 1
        )
    }

    fn value(&mut self) -> Result<Value, String> {
        self.ws();
        self.depth += 1;
        if self.depth > 32 {
            return Err("JSON nested deeper than 32 levels".to_owned());
        }
        let v =
            match self.s.get(self.i) {
                Some(b'{') => {
                    self.i += 1;
                    let mut items = Vec::new();
                    self.ws();
                    if self.s.get(self.i) == Some(&b'}') {
                        self.i += 1;
                    } else {
                        loop {
                            self.ws();
                            let key = self.string()?;
                            self.ws();
                            if self.s.get(self.i) != Some(&b':') {
                                return Err(self.expected("':'"));
                            }
                            self.i += 1;
                            items.push((key, self.value()?));
                            self.ws();
                            match self.s.get(self.i) {
                                Some(b',') => self.i += 1,
                                Some(b'}') => {
                                    self.i += 1;
                                    break;
                                }
                                _ => return Err(self.expected("',' or '}'")),
                            }
                        }
                    }
                    Value::Object(items)
                }
                Some(b'[') => {
                    self.i += 1;
                    let mut items = Vec::new();
                    self.ws();
                    if self.s.get(self.i) == Some(&b']') {
                        self.i += 1;
                    } else {
                        loop {
                            items.push(self.value()?);
                            self.ws();
                            match self.s.get(self.i) {
                                Some(b',') => self.i += 1,
                                Some(b']') => {
                                    self.i += 1;
                                    break;
                                }
                                _ => return Err(self.expected("',' or ']'")),
                            }
                        }
                    }
                    Value::Array(items)
                }
                Some(b'"') => Value::Text(self.string()?),
                Some(_) => {
                    let start = self.i;
                    while self.s.get(self.i).is_some_and(|c| {
                        !matches!(c, b',' | b'}' | b']') && !c.is_ascii_whitespace()
                    }) {
                        self.i += 1;
                    }
                    let word = std::str::from_utf8(&self.s[start..self.i]).unwrap_or("");
                    match word {
                        "" => return Err(self.expected("a value")),
                        "null" => Value::Other("null"),
                        "true" => Value::Other("true"),
                        "false" => Value::Other("false"),
                        w => Value::Text(w.to_owned()),
                    }
                }
                None => return Err(self.expected("a value")),
            };
        self.depth -= 1;
        Ok(v)
    }

    fn string(&mut self) -> Result<String, String> {
        if self.s.get(self.i) != Some(&b'"') {
            return Err(self.expected("a string"));
        }
        self.i += 1;
        let start = self.i;
        while let Some(&c) = self.s.get(self.i) {
            match c {
                b'"' => {
                    let text = String::from_utf8_lossy(&self.s[start..self.i]).into_owned();
                    self.i += 1;
                    return Ok(text);
                }
                b'\\' => self.i += 2,
                _ => self.i += 1,
            }
        }
        Err("a JSON string is not closed".to_owned())
    }
}
