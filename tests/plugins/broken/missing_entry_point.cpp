// A library that claims (in its manifest) to be a swell plugin but exports no
// swell_plugin_entry: the core must say "not a swell plugin".
extern "C" int swell_something_else() {
    return 42;
}
