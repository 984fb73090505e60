// The .aip grammar against docs/language.md: every declaration of the reference parsed into the
// expected AST (node kinds, names, values, byte spans checked against the text), and the AST dump.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "aip/grammar/dump.hpp"
#include "aip/grammar/parse.hpp"
#include "grammar/parse_support.hpp"

namespace aip::grammar {
namespace {

using testing::as;
using testing::fig2;
using testing::names_of;
using testing::only;
using testing::params_of;
using testing::Parsed;
using testing::replace_task;
using testing::texts_of;

// --- declarations, one per section of docs/language.md ---------------------------------------------

TEST(Parse, Imports) {
  Parsed p(
      "import \"stdlib/primitives.aip\"\n"
      "import \"stdlib/objects\"          # the .aip suffix may be left out\n");
  ASSERT_EQ(p.messages(), "");
  ASSERT_EQ(p.file.decls.size(), 2U);
  const auto* a = as<ast::Import>(p.file.decls[0]);
  const auto* b = as<ast::Import>(p.file.decls[1]);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->path.value, "stdlib/primitives.aip");
  EXPECT_EQ(b->path.value, "stdlib/objects");
  EXPECT_EQ(p.span(*a), "import \"stdlib/primitives.aip\"");
  EXPECT_EQ(a->begin, 0U);
  EXPECT_EQ(p.span(a->path), "\"stdlib/primitives.aip\"");
  EXPECT_EQ(p.span(*b), "import \"stdlib/objects\"");  // the comment is not part of the node
}

TEST(Parse, Primitives) {
  Parsed p(
      "primitive grasp(O? : physical-object)\n"
      "primitive push(O? : physical-object, Distance? : length)\n"
      "primitive move-to(Place? : location)\n"
      "primitive wait()\n"
      "primitive look(Where?)\n");
  ASSERT_EQ(p.messages(), "");
  ASSERT_EQ(p.file.decls.size(), 5U);
  const auto* push = as<ast::Primitive>(p.file.decls[1]);
  ASSERT_TRUE(push);
  EXPECT_EQ(push->name.name, "push");
  EXPECT_EQ(params_of(push->params), (std::vector<std::string>{"O : physical-object", "Distance : length"}));
  EXPECT_EQ(p.span(push->params[1]), "Distance? : length");
  EXPECT_EQ(p.span(push->params[1].var), "Distance?");
  EXPECT_EQ(p.span(push->params[1].type->name), "length");
  EXPECT_EQ(p.span(push->name), "push");
  EXPECT_EQ(as<ast::Primitive>(p.file.decls[2])->name.name, "move-to");
  EXPECT_TRUE(as<ast::Primitive>(p.file.decls[3])->params.empty());
  EXPECT_EQ(params_of(as<ast::Primitive>(p.file.decls[4])->params), (std::vector<std::string>{"Where"}));
}

TEST(Parse, CharacteristicWithProperties) {
  Parsed p(
      "characteristic removable-object : physical-object {\n"
      "  attached-p : bool = yes        # property: name : type [= default]\n"
      "  attached-to : object = nil\n"
      "  depth : length = 0 m\n"
      "  parts-list : set of object = {}\n"
      "  mass : mass\n"
      "}\n");
  const auto& c = only<ast::Characteristic>(p);
  EXPECT_EQ(c.name.name, "removable-object");
  EXPECT_EQ(names_of(c.bases), (std::vector<std::string>{"physical-object"}));
  ASSERT_EQ(c.members.size(), 5U);
  const auto* attached = as<ast::Property>(c.members[0]);
  ASSERT_TRUE(attached);
  EXPECT_EQ(attached->name.name, "attached-p");
  EXPECT_EQ(to_source(attached->type), "bool");
  ASSERT_TRUE(attached->default_value);
  ASSERT_TRUE(as<ast::BoolLit>(*attached->default_value));
  EXPECT_TRUE(as<ast::BoolLit>(*attached->default_value)->value);
  EXPECT_EQ(p.span(*attached), "attached-p : bool = yes");

  const auto* to = as<ast::Property>(c.members[1]);
  EXPECT_EQ(to_source(to->type), "object");  // a keyword as a type
  EXPECT_TRUE(as<ast::NilLit>(*to->default_value));

  const auto* depth = as<ast::Property>(c.members[2]);
  const auto* zero = as<ast::Quantity>(*depth->default_value);
  ASSERT_TRUE(zero);
  EXPECT_EQ(zero->number, "0");
  EXPECT_EQ(zero->unit, "m");
  EXPECT_EQ(p.span(*zero), "0 m");

  const auto* parts = as<ast::Property>(c.members[3]);
  EXPECT_TRUE(parts->type.is_set);
  EXPECT_EQ(parts->type.name.name, "object");
  EXPECT_EQ(p.span(parts->type), "set of object");
  ASSERT_TRUE(as<ast::SetLit>(*parts->default_value));
  EXPECT_TRUE(as<ast::SetLit>(*parts->default_value)->items.empty());

  const auto* mass = as<ast::Property>(c.members[4]);
  EXPECT_EQ(mass->name.name, "mass");  // a dimension's name is an ordinary name
  EXPECT_FALSE(mass->default_value);

  EXPECT_EQ(c.begin, 0U);
  EXPECT_EQ(c.end, p.text().size() - 1);  // up to the closing brace, not the newline
}

TEST(Parse, CharacteristicWithoutBraces) {
  Parsed p(
      "characteristic pcb : replaceable-object, fragile-object\n"
      "characteristic thing\n"
      "characteristic empty : thing {}\n");
  ASSERT_EQ(p.messages(), "");
  ASSERT_EQ(p.file.decls.size(), 3U);
  const auto* pcb = as<ast::Characteristic>(p.file.decls[0]);
  EXPECT_EQ(names_of(pcb->bases), (std::vector<std::string>{"replaceable-object", "fragile-object"}));
  EXPECT_EQ(p.span(*pcb), "characteristic pcb : replaceable-object, fragile-object");
  const auto* thing = as<ast::Characteristic>(p.file.decls[1]);
  EXPECT_TRUE(thing->bases.empty());
  EXPECT_TRUE(thing->members.empty());
  EXPECT_EQ(p.span(*thing), "characteristic thing");
  EXPECT_TRUE(as<ast::Characteristic>(p.file.decls[2])->members.empty());
}

TEST(Parse, ObjectsAndAgents) {
  Parsed p(
      "object rack-1 : rack { power-status = on  parts = {slot-1, slot-2, slot-3} }\n"
      "object slot-3 : slot { parent-object = rack-1  occupied = yes  coordinates = (0.40 m, 0.10 m, 1.20 m) }\n"
      "object board-7 : pcb { mass = 0.4 kg  attached-to = slot-3  parent = slot-3 }\n"
      "agent puma-560 : one-arm-robot, vision, force-torque { payload = 2.5 kg  reach = 0.86 m }\n"
      "object bare : thing\n");
  ASSERT_EQ(p.messages(), "");
  ASSERT_EQ(p.file.decls.size(), 5U);

  const auto* rack = as<ast::Instance>(p.file.decls[0]);
  ASSERT_TRUE(rack);
  EXPECT_EQ(rack->kind, "object");
  EXPECT_EQ(rack->name.name, "rack-1");
  EXPECT_EQ(names_of(rack->characteristics), (std::vector<std::string>{"rack"}));
  ASSERT_EQ(rack->members.size(), 2U);
  const auto* power = as<ast::Assignment>(rack->members[0]);
  ASSERT_TRUE(power);
  EXPECT_EQ(power->name.name, "power-status");
  ASSERT_TRUE(as<ast::Identifier>(power->value));  // the keyword `on` as a symbol value
  EXPECT_EQ(as<ast::Identifier>(power->value)->name, "on");
  EXPECT_EQ(p.span(*power), "power-status = on");
  const auto* parts = as<ast::SetLit>(as<ast::Assignment>(rack->members[1])->value);
  ASSERT_TRUE(parts);
  ASSERT_EQ(parts->items.size(), 3U);
  EXPECT_EQ(to_source(parts->items[2]), "slot-3");
  EXPECT_TRUE(as<ast::Identifier>(parts->items[0]));
  EXPECT_EQ(p.span(*parts), "{slot-1, slot-2, slot-3}");

  const auto* slot = as<ast::Instance>(p.file.decls[1]);
  const auto* where = as<ast::Triple>(as<ast::Assignment>(slot->members[2])->value);
  ASSERT_TRUE(where);
  EXPECT_EQ(where->x.number, "0.40");
  EXPECT_EQ(where->y.number, "0.10");
  EXPECT_EQ(where->z.number, "1.20");
  EXPECT_EQ(where->z.unit, "m");
  EXPECT_EQ(p.span(*where), "(0.40 m, 0.10 m, 1.20 m)");
  EXPECT_TRUE(as<ast::BoolLit>(as<ast::Assignment>(slot->members[1])->value)->value);

  const auto* board = as<ast::Instance>(p.file.decls[2]);
  const auto* mass = as<ast::Quantity>(as<ast::Assignment>(board->members[0])->value);
  EXPECT_EQ(mass->number + " " + mass->unit, "0.4 kg");
  EXPECT_EQ(as<ast::Identifier>(as<ast::Assignment>(board->members[2])->value)->name, "slot-3");

  const auto* puma = as<ast::Instance>(p.file.decls[3]);
  EXPECT_EQ(puma->kind, "agent");
  EXPECT_EQ(names_of(puma->characteristics), (std::vector<std::string>{"one-arm-robot", "vision", "force-torque"}));
  EXPECT_EQ(p.span(puma->characteristics[2]), "force-torque");
  EXPECT_EQ(as<ast::Quantity>(as<ast::Assignment>(puma->members[1])->value)->unit, "m");

  const auto* bare = as<ast::Instance>(p.file.decls[4]);
  EXPECT_TRUE(bare->members.empty());
  EXPECT_EQ(p.span(*bare), "object bare : thing");
}

TEST(Parse, PaperFigure2Constraint) {
  Parsed p(fig2);
  const auto& c = only<ast::Constraint>(p);
  ASSERT_TRUE(c.characteristic);
  EXPECT_EQ(c.characteristic->name, "pcb");
  EXPECT_EQ(c.primitive.name, "push");
  EXPECT_EQ(params_of(c.params), (std::vector<std::string>{"Distance"}));
  ASSERT_EQ(c.blocks.size(), 3U);
  EXPECT_EQ(c.blocks[0].kind, "subgoals");
  EXPECT_EQ(c.blocks[1].kind, "main-effects");
  EXPECT_EQ(c.blocks[2].kind, "side-effects");
  EXPECT_EQ(texts_of(c.blocks[0].conditions),
            (std::vector<std::string>{"pcb.attached-p = no", "Slot?.occupied = no", "Slot?.parent-object = P-Obj?",
                                      "P-Obj?.power-status = off", "pcb.coordinates = Slot?.observation-pt",
                                      "pcb.depth = Distance?"}));
  EXPECT_EQ(texts_of(c.blocks[1].conditions), (std::vector<std::string>{"pcb.attached-to = Slot?"}));
  EXPECT_EQ(texts_of(c.blocks[2].conditions),
            (std::vector<std::string>{"pcb.attached-p = yes", "pcb.coordinates = Slot?.coordinates"}));

  // The kinds behind the text: roots, attributes and operands.
  const std::vector<ast::Condition>& sub = c.blocks[0].conditions;
  const auto* lhs0 = as<ast::Path>(sub[0].lhs);
  ASSERT_TRUE(lhs0);
  EXPECT_EQ(as<ast::Identifier>(lhs0->root)->name, "pcb");  // the characteristic's own name as the root
  EXPECT_EQ(names_of(lhs0->attrs), (std::vector<std::string>{"attached-p"}));
  EXPECT_FALSE(as<ast::BoolLit>(sub[0].rhs)->value);
  EXPECT_EQ(as<ast::Variable>(as<ast::Path>(sub[1].lhs)->root)->name, "Slot");
  EXPECT_EQ(as<ast::Variable>(sub[2].rhs)->name, "P-Obj");
  EXPECT_EQ(as<ast::Identifier>(sub[3].rhs)->name, "off");
  const auto* observation = as<ast::Path>(sub[4].rhs);
  ASSERT_TRUE(observation);
  EXPECT_EQ(as<ast::Variable>(observation->root)->name, "Slot");
  EXPECT_EQ(as<ast::Variable>(sub[5].rhs)->name, "Distance");

  // Spans against the text.
  EXPECT_EQ(c.begin, 0U);
  EXPECT_EQ(c.end, p.text().size() - 1);
  EXPECT_EQ(p.span(c.blocks[1]), "main-effects { pcb.attached-to = Slot? }");
  EXPECT_EQ(p.span(sub[2]), "Slot?.parent-object = P-Obj?");
  EXPECT_EQ(p.span(*as<ast::Path>(sub[2].lhs)), "Slot?.parent-object");
  EXPECT_EQ(p.span(lhs0->attrs[0]), "attached-p");
  EXPECT_EQ(p.span(*observation), "Slot?.observation-pt");
  EXPECT_EQ(p.sources.file(p.id).position(c.blocks[2].begin).line, 7U);
  EXPECT_EQ(p.sources.file(p.id).position(c.blocks[2].begin).column, 3U);
}

TEST(Parse, ConstraintInsideCharacteristicAndAgentMembers) {
  Parsed p(
      "characteristic arm : limb {\n"
      "  payload : mass\n"
      "  on grasp(A?, O?) {\n"
      "    preconditions { self.holding = nil   O?.mass <= self.payload }\n"
      "    main-effects  { self.holding = O? }\n"
      "  }\n"
      "}\n");
  const auto& arm = only<ast::Characteristic>(p);
  ASSERT_EQ(arm.members.size(), 2U);
  const auto* grasp = as<ast::Constraint>(arm.members[1]);
  ASSERT_TRUE(grasp);
  EXPECT_FALSE(grasp->characteristic);
  EXPECT_EQ(grasp->primitive.name, "grasp");
  EXPECT_EQ(params_of(grasp->params), (std::vector<std::string>{"A", "O"}));
  ASSERT_EQ(grasp->blocks.size(), 2U);
  const auto& pre = grasp->blocks[0].conditions;
  EXPECT_EQ(texts_of(pre), (std::vector<std::string>{"self.holding = nil", "O?.mass <= self.payload"}));
  EXPECT_TRUE(as<ast::SelfRef>(as<ast::Path>(pre[0].lhs)->root));
  EXPECT_TRUE(as<ast::NilLit>(pre[0].rhs));
  EXPECT_EQ(pre[1].op, "<=");
  EXPECT_TRUE(as<ast::SelfRef>(as<ast::Path>(pre[1].rhs)->root));
  EXPECT_EQ(p.span(*grasp).substr(0, 16), "on grasp(A?, O?)");
  EXPECT_EQ(p.span(*grasp).back(), '}');
}

TEST(Parse, AgentCanAndEmit) {
  Parsed p(
      "agent puma-560 : one-arm-robot, vision, force-torque {\n"
      "  payload = 2.5 kg   reach = 0.86 m\n"
      "  can { grasp, release, move-to, carry-to, push, pull, raise, lower, rotate-cw, rotate-ccw }\n"
      "  emit val2 grasp(O?) \"CLOSEI\"\n"
      "  emit val2 move-to(P?) { \"APPRO {P?}, 50.0\" \"MOVES {P?}\" }\n"
      "}\n");
  const auto& puma = only<ast::Instance>(p);
  ASSERT_EQ(puma.members.size(), 5U);
  const auto* can = as<ast::Can>(puma.members[2]);
  ASSERT_TRUE(can);
  EXPECT_EQ(names_of(can->primitives),
            (std::vector<std::string>{"grasp", "release", "move-to", "carry-to", "push", "pull", "raise", "lower",
                                      "rotate-cw", "rotate-ccw"}));
  EXPECT_EQ(p.span(*can).substr(0, 13), "can { grasp, ");
  const auto* one = as<ast::Emit>(puma.members[3]);
  ASSERT_TRUE(one);
  EXPECT_EQ(one->target.name, "val2");
  EXPECT_EQ(one->primitive.name, "grasp");
  EXPECT_EQ(params_of(one->params), (std::vector<std::string>{"O"}));
  ASSERT_EQ(one->lines.size(), 1U);
  EXPECT_EQ(one->lines[0].value, "CLOSEI");
  EXPECT_EQ(p.span(*one), "emit val2 grasp(O?) \"CLOSEI\"");
  const auto* two = as<ast::Emit>(puma.members[4]);
  ASSERT_TRUE(two);
  ASSERT_EQ(two->lines.size(), 2U);
  EXPECT_EQ(two->lines[0].value, "APPRO {P?}, 50.0");  // placeholders stay as written
  EXPECT_EQ(two->lines[1].value, "MOVES {P?}");
  EXPECT_EQ(p.span(two->lines[1]), "\"MOVES {P?}\"");
}

TEST(Parse, TaskReplaceWithSubtasksAndLinks) {
  Parsed p(replace_task);
  const auto& t = only<ast::Task>(p);
  EXPECT_EQ(t.name.name, "replace");
  EXPECT_EQ(params_of(t.params), (std::vector<std::string>{"Old : replaceable-object"}));
  ASSERT_EQ(t.members.size(), 10U);

  const auto* pre = as<ast::Block>(t.members[0]);
  ASSERT_TRUE(pre);
  EXPECT_EQ(pre->kind, "preconditions");
  EXPECT_EQ(texts_of(pre->conditions), (std::vector<std::string>{"Old?.attached-to = Slot?"}));

  struct Expected {
    const char* label;
    const char* call;
    std::vector<std::string> args;
  };
  const std::vector<Expected> subtasks = {{"isolate", "isolate", {"Old?"}},
                                          {"remove", "remove", {"Old?"}},
                                          {"discard", "discard", {"Old?"}},
                                          {"get-new", "fetch-new", {"New? : replaceable-object"}},
                                          {"install", "install", {"New?", "Slot?"}}};
  for (std::size_t k = 0; k < subtasks.size(); ++k) {
    const auto* s = as<ast::Subtask>(t.members[1 + k]);
    ASSERT_TRUE(s) << k;
    EXPECT_EQ(s->label.name, subtasks[k].label);
    EXPECT_EQ(s->call.name.name, subtasks[k].call);
    std::vector<std::string> args;
    for (const ast::Arg& a : s->call.args) args.push_back(to_source(a.value) + (a.type ? " : " + to_source(*a.type) : ""));
    EXPECT_EQ(args, subtasks[k].args) << subtasks[k].label;
  }
  const auto* get_new = as<ast::Subtask>(t.members[4]);
  EXPECT_EQ(p.span(*get_new), "get-new : fetch-new(New? : replaceable-object)");
  EXPECT_EQ(p.span(get_new->call), "fetch-new(New? : replaceable-object)");
  EXPECT_EQ(p.span(get_new->call.args[0]), "New? : replaceable-object");
  EXPECT_TRUE(as<ast::Variable>(get_new->call.args[0].value));

  const std::vector<std::array<const char*, 2>> links = {
      {"isolate", "remove"}, {"remove", "discard"}, {"remove", "install"}, {"get-new", "install"}};
  for (std::size_t k = 0; k < links.size(); ++k) {
    const auto* l = as<ast::Link>(t.members[6 + k]);
    ASSERT_TRUE(l) << k;
    EXPECT_EQ(l->from.name, links[k][0]);
    EXPECT_EQ(l->to.name, links[k][1]);
    EXPECT_EQ(names_of(l->relation.bases), (std::vector<std::string>{"<", "m"}));
  }
  const auto* last = as<ast::Link>(t.members[9]);
  EXPECT_EQ(p.span(*last), "get-new [<, m] install");
  EXPECT_EQ(p.span(last->relation), "[<, m]");
  EXPECT_EQ(p.span(last->relation.bases[1]), "m");
}

TEST(Parse, LinkNotations) {
  Parsed p(
      "task t() {\n"
      "  a [<, m] b   a ( < m ) b   a < b   a [] b   a () b   a m b\n"
      "  a [<, >, =, m, mi, o, oi, d, di, s, si, f, fi] b\n"
      "  a (< > = m mi o oi d di s si f fi) b\n"
      "}\n");
  const auto& t = only<ast::Task>(p);
  ASSERT_EQ(t.members.size(), 8U);
  std::vector<std::vector<std::string>> sets;
  for (const ast::TaskMember& m : t.members) sets.push_back(names_of(as<ast::Link>(m)->relation.bases));
  const std::vector<std::string> all = {"<", ">", "=", "m", "mi", "o", "oi", "d", "di", "s", "si", "f", "fi"};
  EXPECT_EQ(sets, (std::vector<std::vector<std::string>>{
                      {"<", "m"}, {"<", "m"}, {"<"}, {}, {}, {"m"}, all, all}));
  EXPECT_EQ(p.span(as<ast::Link>(t.members[1])->relation), "( < m )");
  EXPECT_EQ(p.span(*as<ast::Link>(t.members[2])), "a < b");
}

TEST(Parse, ProblemsWithGoalsOrPerform) {
  Parsed p(
      "problem replace-board-7 {\n"
      "  init { rack-1.power-status = on }             # changes to the declared world\n"
      "  goal { board-9.attached-to = slot-3   board-7.attached-to = discard-bin }\n"
      "  agents { puma-560, crew-novice }              # optional: who may do it\n"
      "}\n"
      "problem swap-pump {\n"
      "  perform replace(pump-27)                      # or: a task to perform\n"
      "  object spare : pump { mass = 3 kg }\n"
      "}\n");
  ASSERT_EQ(p.messages(), "");
  ASSERT_EQ(p.file.decls.size(), 2U);
  const auto* first = as<ast::Problem>(p.file.decls[0]);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->name.name, "replace-board-7");
  ASSERT_EQ(first->members.size(), 3U);
  const auto* init = as<ast::StateBlock>(first->members[0]);
  EXPECT_EQ(init->kind, "init");
  EXPECT_EQ(texts_of(init->conditions), (std::vector<std::string>{"rack-1.power-status = on"}));
  const auto* goal = as<ast::StateBlock>(first->members[1]);
  EXPECT_EQ(goal->kind, "goal");
  EXPECT_EQ(texts_of(goal->conditions),
            (std::vector<std::string>{"board-9.attached-to = slot-3", "board-7.attached-to = discard-bin"}));
  const auto* agents = as<ast::AgentList>(first->members[2]);
  EXPECT_EQ(names_of(agents->agents), (std::vector<std::string>{"puma-560", "crew-novice"}));
  EXPECT_EQ(p.span(*agents), "agents { puma-560, crew-novice }");

  const auto* second = as<ast::Problem>(p.file.decls[1]);
  ASSERT_EQ(second->members.size(), 2U);
  const auto* perform = as<ast::Perform>(second->members[0]);
  ASSERT_TRUE(perform);
  EXPECT_EQ(perform->call.name.name, "replace");
  EXPECT_EQ(to_source(perform->call.args[0].value), "pump-27");
  EXPECT_EQ(p.span(*perform), "perform replace(pump-27)");
  const auto* spare = as<ast::Instance>(second->members[1]);
  ASSERT_TRUE(spare);
  EXPECT_EQ(spare->name.name, "spare");
}

TEST(Parse, ConditionsOperatorsOperandsAndSeparators) {
  Parsed p(
      "on c p() {\n"
      "  preconditions {\n"
      "    self.a = 1, self.b != 2; self.c < 3 self.d <= 4 kg, self.e > -5 self.f >= 1e-3\n"
      "    Slot?.parent-object.power-status = on\n"
      "    self.g = \"text\"  self.h = {a, 2 m, \"s\", yes, nil, V?}  self.i = (1 m, 2 m, 3 m)\n"
      "    V? = W?   self.j = self.k\n"
      "  }\n"
      "}\n");
  const auto& c = only<ast::Constraint>(p);
  ASSERT_EQ(c.blocks.size(), 1U);
  const auto& cs = c.blocks[0].conditions;
  EXPECT_EQ(texts_of(cs), (std::vector<std::string>{
                              "self.a = 1", "self.b != 2", "self.c < 3", "self.d <= 4 kg", "self.e > -5",
                              "self.f >= 1e-3", "Slot?.parent-object.power-status = on", "self.g = \"text\"",
                              "self.h = {a, 2 m, \"s\", yes, nil, V?}", "self.i = (1 m, 2 m, 3 m)", "V? = W?",
                              "self.j = self.k"}));
  EXPECT_EQ(names_of(as<ast::Path>(cs[6].lhs)->attrs), (std::vector<std::string>{"parent-object", "power-status"}));
  EXPECT_EQ(p.span(cs[1]), "self.b != 2");  // the separator is not part of a condition
  const auto* set = as<ast::SetLit>(cs[8].rhs);
  ASSERT_TRUE(set);
  ASSERT_EQ(set->items.size(), 6U);
  EXPECT_TRUE(as<ast::Identifier>(set->items[0]));
  EXPECT_TRUE(as<ast::Quantity>(set->items[1]));
  EXPECT_TRUE(as<ast::StringLit>(set->items[2]));
  EXPECT_TRUE(as<ast::BoolLit>(set->items[3]));
  EXPECT_TRUE(as<ast::NilLit>(set->items[4]));
  EXPECT_TRUE(as<ast::Variable>(set->items[5]));
  EXPECT_TRUE(as<ast::Variable>(cs[10].lhs));
  EXPECT_TRUE(as<ast::Path>(cs[11].rhs));
}


TEST(Dump, OneNodePerLineWithPositions) {
  Parsed p(
      "primitive push(O? : physical-object, Distance? : length)\n"
      "object b : pcb { mass = 0.4 kg  parts = {x, y} }\n"
      "task t(A?) {\n  s : push(A?, 3 cm)\n  s < s\n}\n");
  EXPECT_EQ(p.dump(),
            "primitive push @1:1\n"
            "  param O? : physical-object @1:16\n"
            "  param Distance? : length @1:38\n"
            "object b : pcb @2:1\n"
            "  value mass = 0.4 kg @2:18\n"
            "  value parts = {x, y} @2:33\n"
            "task t @3:1\n"
            "  param A? @3:8\n"
            "  subtask s @4:3\n"
            "    call push @4:7\n"
            "      arg A? @4:12\n"
            "      arg 3 cm @4:16\n"
            "  link s [<] s @5:3\n");
}

}  // namespace
}  // namespace aip::grammar
